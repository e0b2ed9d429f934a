#pragma once
// Starting the workbench: the application object, the translator, the workbench state on the
// chosen rig and the main window (rebuilt when the language changes), or the screenshot tour.
#include <string>

namespace stria::gui {

struct GuiOptions {
  std::string rig;       // rig file; empty: the built-in paper rig
  std::string project;   // project file to open
  std::string session;   // session folder (default: a new one under ~/Stria/sessions)
  std::string tour_dir;  // run the screenshot tour, write PNGs here, then quit
  std::string language;  // "", "en", "zh_CN": overrides the saved choice
};

int runGui(const GuiOptions& options);

// Installs the translation for `locale` ("" = the saved setting, else the system's) on the
// application; returns the locale actually loaded ("en" when none matched).
std::string installTranslation(const std::string& locale);

}  // namespace stria::gui
