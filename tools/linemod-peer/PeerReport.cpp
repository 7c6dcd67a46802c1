#include "PeerReport.h"

#include <opencv2/core/version.hpp>

#include <cmath>

#include "hf/io/AtomicFile.h"
#include "hf/io/Json.h"

namespace hf::peer {
namespace {

double finite(double v) { return std::isfinite(v) ? v : 0.0; }

void writeResult(io::JsonWriter& w, const eval::DepthEvaluation& r) {
  eval::writeEvaluationSummary(w, r);
  w.field("ms_per_frame", finite(1e3 * r.secondsPerFrame));
}

}  // namespace

std::string formatPeerReport(const PeerReport& report) {
  io::JsonWriter w;
  w.beginObject();
  w.field("tool", "hf-linemod-peer");
  w.field("opencv", CV_VERSION);
  w.key("options");
  w.beginObject();
  w.field("detector", "cv::linemod::getDefaultLINEMOD (ColorGradient + DepthNormal, T = 5, 8)");
  w.field("depth_range_mm", report.options.depthRangeMm);
  w.field("min_mask_pixels", report.options.minMaskPixels);
  w.field("train_every", report.options.trainEvery);
  w.field("max_train_frames", std::int64_t(report.options.maxTrainFrames));
  w.field("match_threshold_percent", report.options.matchThreshold);
  w.field("nms_radius_m", report.options.nmsRadius);
  w.field("max_detections", report.options.maxDetections);
  w.field("detection_radius_m", 0.30);
  w.field("threshold_step", 0.002);
  w.endObject();
  const TrainingSummary& t = report.training;
  w.key("training");
  w.beginObject();
  w.field("folder", report.trainingFolder);
  w.field("frames", std::int64_t(t.frames));
  w.field("objects", std::int64_t(t.objects));
  w.field("templates", std::int64_t(t.templates));
  w.field("objects_too_small", std::int64_t(t.tooSmall));
  w.field("objects_failed", std::int64_t(t.failed));
  w.key("templates_per_class");
  w.beginObject();
  for (const auto& [classId, count] : t.templatesPerClass) w.field(std::to_string(classId), std::int64_t(count));
  w.endObject();
  w.field("seconds", finite(t.seconds));
  w.field("extraction_seconds", finite(t.extractionSeconds));
  w.field("cpu_seconds", finite(t.cpuSeconds));
  w.endObject();
  w.key("test");
  w.beginObject();
  w.field("folder", report.testFolder);
  w.field("sequences", report.testSequences);
  w.field("frames", std::int64_t(report.multi.frames));
  w.field("ms_per_frame", finite(1e3 * report.multi.secondsPerFrame));
  w.field("cpu_ms_per_frame", finite(1e3 * report.testCpuSecondsPerFrame));
  w.endObject();
  w.key("single_class");
  w.beginObject();
  w.field("sequences", report.singleSequences);
  writeResult(w, report.single);
  w.endObject();
  w.key("multi_class");
  w.beginObject();
  w.field("sequences", report.testSequences);
  writeResult(w, report.multi);
  w.endObject();
  w.endObject();
  return w.text() + "\n";
}

void writePeerReport(const std::filesystem::path& out, const PeerReport& report) {
  std::filesystem::create_directories(out);
  eval::ReportContext context;
  context.testFolder = report.testFolder;
  context.device = "cpu (OpenCV LINEMOD)";
  eval::writeEvaluationFiles(out / "single", {report.single}, context);
  eval::writeEvaluationFiles(out / "multi", {report.multi}, context);
  io::writeFileAtomic(out / "report.json", formatPeerReport(report));
}

}  // namespace hf::peer
