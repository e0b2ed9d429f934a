// The tour's wizard screens: camera, galvo, hand-eye + tool, each page after its step.
#include "app/gui/tour.h"

namespace stria::gui {

void Tour::addWizardSteps(std::vector<Step>& steps) { (void)steps; }

}  // namespace stria::gui
