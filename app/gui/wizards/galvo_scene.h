#pragma once
// The galvo result in 3D (camera frame): a translucent quad per calibrated laser plane across the
// area the boards covered, the galvo axis, the cam and galvo frames, and the board poses.
#include <vector>

#include "core/camera/board.h"
#include "core/camera/camera_model.h"
#include "core/galvo/galvo_model.h"
#include "core/geometry/transform.h"

namespace stria::widgets {
class SceneView;
}

namespace stria::gui {

// Replaces the view's content with the planes at `voltages`, the axis, the frames and the boards.
// Without boards the planes reach from the axis to 900 mm along the beam.
void showGalvoScene(widgets::SceneView& view, const GalvoModel& model,
                    const std::vector<double>& voltages, const std::vector<Pose>& boards_cam,
                    const BoardSpec& board);

}  // namespace stria::gui
