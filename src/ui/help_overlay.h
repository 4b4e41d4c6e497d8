// The F1 help overlay: every key binding, centred over the view.
#pragma once

namespace penumbra::ui {

// Draws the overlay; `open` is cleared when its close box is clicked.
void drawHelpOverlay(bool& open);

}  // namespace penumbra::ui
