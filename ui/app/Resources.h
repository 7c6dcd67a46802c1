#pragma once
// The window's compiled-in resources (resources/houghfusion.qrc: icons, later shaders).

namespace hf::ui {

/// Registers the resources of the static hf_ui library; call before using ":/houghfusion/...".
void initResources();

}  // namespace hf::ui
