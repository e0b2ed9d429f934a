#pragma once
// What the galvo wizard's pages share: the setup's choices, the latest stripe sweep, the solve
// result (in memory until Save) with the camera it was solved with, and the boards for the 3D
// view.
#include <optional>
#include <vector>

#include "core/geometry/transform.h"
#include "core/ops/calibrate_galvo.h"
#include "core/ops/galvo_settings.h"
#include "core/ops/galvo_stripe_range.h"

namespace stria::gui {

struct GalvoWizardState {
  ops::GalvoWizardSettings settings;
  std::optional<ops::StripeRangeResult> stripe_range;
  // Save writes its galvo section (and the camera) into the workbench's calibration file, so
  // nothing there changes before the user saves.
  std::optional<ops::CalibrateGalvoResult> result;
  std::optional<CameraSection> camera;
  std::vector<Pose> display_boards;  // T_cam_board per pose, for the 3D view only
  bool saved = false;
};

}  // namespace stria::gui
