// The settings part of the viewer's panel: one widget per entry of settingsTable(), grouped by the part of the key
// before the dot, with the entry's documentation and range as its tooltip. It only edits the Settings struct.
#pragma once

#include "render/settings.h"

namespace lucent {

// Draws the widgets inside the current ImGui window; returns true when any setting changed this frame.
bool drawSettingsPanel(Settings& settings);

}  // namespace lucent
