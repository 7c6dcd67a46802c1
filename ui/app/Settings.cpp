#include "ui/app/Settings.h"

namespace hf::ui::settings {

QStringList withRecent(QStringList recent, const QString& location) {
  recent.removeAll(location);
  recent.prepend(location);
  while (recent.size() > kMaxRecentSources) recent.removeLast();
  return recent;
}

}  // namespace hf::ui::settings
