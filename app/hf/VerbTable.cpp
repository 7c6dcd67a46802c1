// The one table of `hf` verbs. Adding a verb: write verbs/<Name>Verb.cpp defining its
// declare and run functions (see verbs/InfoVerb.cpp), declare the two here and add its
// row below.

#include "Verb.h"

namespace hf::cli {

void declareInfo(ArgParser& parser);
int runInfo(const VerbContext& context);
void declareConvert(ArgParser& parser);
int runConvert(const VerbContext& context);
void declareSynth(ArgParser& parser);
int runSynth(const VerbContext& context);
void declareTrain(ArgParser& parser);
int runTrain(const VerbContext& context);
void declarePredict(ArgParser& parser);
int runPredict(const VerbContext& context);
void declareDetect(ArgParser& parser);
int runDetect(const VerbContext& context);

const std::vector<Verb>& verbTable() {
  static const std::vector<Verb> table = {
      {"info", "frames, resolution, intrinsics and depth range of a source", declareInfo, runInfo},
      {"convert", "any source into a dataset folder", declareConvert, runConvert},
      {"synth", "synthetic RGB-D benchmarks with exact ground truth", declareSynth, runSynth},
      {"train", "grow a Hough forest from a dataset folder (thesis curfil_train)", declareTrain, runTrain},
      {"predict", "evaluate a forest on a test set: AP, precision-recall, confusion matrix", declarePredict,
       runPredict},
      {"detect", "Hough-forest detection per frame (JSON lines, overlays, timings)", declareDetect, runDetect},
  };
  return table;
}

const Verb* findVerb(std::string_view name) {
  for (const Verb& verb : verbTable())
    if (verb.name == name) return &verb;
  return nullptr;
}

}  // namespace hf::cli
