#include "app/run_headless.h"

namespace salamander::app {

// Window mode is being built in app/window/ (issue: application); until then headless is used.
int runWindow(const Options&) { return -1; }

}  // namespace salamander::app
