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
void declareFuse(ArgParser& parser);
int runFuse(const VerbContext& context);
void declareAte(ArgParser& parser);
int runAte(const VerbContext& context);
void declareAnnotate(ArgParser& parser);
int runAnnotate(const VerbContext& context);
void declareExportBop(ArgParser& parser);
int runExportBop(const VerbContext& context);
void declareTrain(ArgParser& parser);
int runTrain(const VerbContext& context);
void declarePredict(ArgParser& parser);
int runPredict(const VerbContext& context);
void declareDetect(ArgParser& parser);
int runDetect(const VerbContext& context);

// In the order of the pipeline: sources, fusion, annotation, training, evaluation, detection.
const std::vector<Verb>& verbTable() {
  static const std::vector<Verb> table = {
      {"info", "frames, resolution, intrinsics and depth range of a source", declareInfo, runInfo},
      {"convert", "any source into a dataset folder", declareConvert, runConvert},
      {"synth", "synthetic RGB-D benchmarks with exact ground truth", declareSynth, runSynth},
      {"fuse", "KinectFusion: trajectory (TUM format), mesh, timings", declareFuse, runFuse},
      {"ate", "absolute trajectory error of an estimate against ground truth", declareAte, runAte},
      {"annotate", "boxes placed once -> per-frame object poses and masks (a dataset folder)", declareAnnotate, runAnnotate},
      {"export-bop", "a dataset folder in the BOP format", declareExportBop, runExportBop},
      {"train", "grow a Hough forest from a dataset folder (thesis curfil_train)", declareTrain, runTrain},
      {"predict", "evaluate a forest on a test set: AP, precision-recall, confusion matrix", declarePredict, runPredict},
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
