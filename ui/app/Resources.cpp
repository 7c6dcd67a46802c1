#include "ui/app/Resources.h"

#include <QtGlobal>

// Q_INIT_RESOURCE must be used outside any namespace; a static library's resources are
// not registered unless something calls it.
static void initHoughFusionResources() { Q_INIT_RESOURCE(houghfusion); }

namespace hf::ui {

void initResources() { initHoughFusionResources(); }

}  // namespace hf::ui
