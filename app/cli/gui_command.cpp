// `stria gui`: the workbench (app/gui). The CLI and the GUI call the same core/ops operations.
#include <cstdlib>

#include "app/cli/commands.h"
#include "app/gui/gui_main.h"

namespace stria::cli {

int runGui(Args& args) {
  gui::GuiOptions o;
  o.rig = args.value("--rig").value_or("");
  o.project = args.value("--project").value_or("");
  o.session = args.value("--session").value_or("");
  o.language = args.value("--language").value_or("");
  o.tour_dir = args.value("--tour").value_or("");
  args.finish();
  if (!o.language.empty() && o.language != "en" && o.language != "zh_CN" && o.language != "system")
    throw UsageError("gui: --language must be en, zh_CN or system (got '" + o.language + "')");
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))
    throw std::runtime_error(
        "no display: the workbench needs an X server (headless: xvfb-run -a stria gui ...)");
  return gui::runGui(o);
}

}  // namespace stria::cli
