#pragma once
// The review dock ("dock-review"): the ReviewPanel, tabbed with the object mask dock.
// The window adds it after the annotation editing exists (the panel's refine edits its
// box document).

class QMainWindow;

namespace hf::ui {

class BoxDocument;
class EngineController;
class ReviewPanel;
struct Docks;

/// Makes the review panel in a dock of `window`, marks on `docks.timeline`; returns the panel.
ReviewPanel* addReviewDock(QMainWindow& window, Docks& docks, EngineController& engine, BoxDocument& document);

}  // namespace hf::ui
