// hf export-bop DATASET OUT: a dataset folder (or a folder of them) in the BOP format
// (hf/annotate/BopExport.h, docs/annotate.md), checked by reading it back.

#include "ProgressBar.h"
#include "Verb.h"
#include "hf/annotate/BopExport.h"
#include "hf/core/Progress.h"

namespace hf::cli {

void declareExportBop(ArgParser& parser) {
  parser.positional("DATASET", "a dataset folder, or a folder of dataset folders (one BOP scene each)")
      .positional("OUT", "the BOP folder to write (new or empty)")
      .epilog("Example: hf export-bop /tmp/train /tmp/train-bop");
}

int runExportBop(const VerbContext& context) {
  ProgressBar bar(context.err, context.terminal);
  Progress progress(bar.callback());
  const annotate::BopExportSummary summary =
      annotate::exportBop(context.args.positional("DATASET"), context.args.positional("OUT"), progress);
  bar.finish();
  context.out << "exported " << summary.images << " images (" << summary.objects << " objects) in " << summary.scenes
              << (summary.scenes == 1 ? " scene" : " scenes") << " to " << context.args.positional("OUT")
              << " (BOP format, read back and checked)\n";
  return 0;
}

}  // namespace hf::cli
