#include "resources/resources.h"

#include <QtCore/qglobal.h>

// Q_INIT_RESOURCE declares a function of the global namespace: called from here, outside ours.
static void InitLintelQrc() { Q_INIT_RESOURCE(lintel); }

namespace lintel {

void InitResources() {
  static const bool done = (InitLintelQrc(), true);  // once, from whichever window comes first
  (void)done;
}

}  // namespace lintel
