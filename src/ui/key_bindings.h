// Every key and mouse binding of the previewer, in one table: the help overlay (F1) lists it
// and the viewer's input code (app/viewer_controls.cpp) implements each entry.
#pragma once
#include <vector>

namespace penumbra::ui {

struct KeyBinding {
  const char* keys;    // as printed, e.g. "L + left drag"
  const char* action;  // what it does
};

const std::vector<KeyBinding>& keyBindings();

}  // namespace penumbra::ui
