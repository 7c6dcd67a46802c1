#pragma once
// report.json of hf-linemod-peer: the conditions (OpenCV version, LINEMOD parameters,
// training and test folders), the training time, the test time per frame, and the
// single-class and multi-class results in the same terms as `hf predict`'s report.json.
//
//   {"tool":"hf-linemod-peer","opencv":"4.6.0","options":{...},
//    "training":{"folder":..,"frames":288,"templates":288,"seconds":41.2,...},
//    "test":{"folder":..,"frames":48,"ms_per_frame":812.3},
//    "single_class":{"sequences":2,"frames":12,"objects":41,"average_precision":0.41,...},
//    "multi_class":{...}}

#include <filesystem>
#include <string>

#include "LinemodModel.h"
#include "hf/eval/Report.h"

namespace hf::peer {

struct PeerReport {
  std::string trainingFolder;
  std::string testFolder;
  LinemodOptions options;
  TrainingSummary training;
  int singleSequences = 2;
  int testSequences = 0;
  eval::DepthEvaluation single;  ///< the first singleSequences sequences
  eval::DepthEvaluation multi;   ///< every test sequence
  double testCpuSecondsPerFrame = 0.0;
};

/// The JSON text (every number finite).
std::string formatPeerReport(const PeerReport& report);

/// Writes OUT/report.json, and OUT/single/ and OUT/multi/ with the files of `hf predict`
/// (performance.data, precision_recall.data, confusion_matrix.data, report.json,
/// precision_recall.png; the "depth" column is 0), each atomically.
void writePeerReport(const std::filesystem::path& out, const PeerReport& report);

}  // namespace hf::peer
