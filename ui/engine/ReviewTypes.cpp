#include "ui/engine/ReviewTypes.h"

namespace hf::ui {

void registerReviewTypes() {
  qRegisterMetaType<RewriteRequest>();
  qRegisterMetaType<RewriteProgress>();
  qRegisterMetaType<RefineOutcome>();
}

}  // namespace hf::ui
