// The settings part of the viewer's panel: one widget per entry of settingsTable(), grouped by the part of the key
// before the dot, with the entry's documentation and values as its tooltip. It only edits the Settings struct, and
// every edit goes through the table's validation (applyPanelEdit), as `--set` and settings files do.
#pragma once

#include <string>

#include "render/settings.h"

namespace lucent {

// What the panel does with one edited value (JSON text, as `--set` takes it): assigns it through the settings
// table. Returns the error line (origin "viewer") and leaves `settings` unchanged when the value is not one the
// key takes; returns an empty string when applied.
std::string applyPanelEdit(Settings& settings, const std::string& key, const std::string& valueJson);

// Draws the widgets inside the current ImGui window; returns true when any setting changed this frame. A rejected
// edit leaves the setting as it was and its error in `error`.
bool drawSettingsPanel(Settings& settings, std::string& error);

}  // namespace lucent
