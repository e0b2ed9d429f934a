#pragma once
// A calibration file whose camera section is the rig's TRUE camera, for tests of a later step
// (laser planes, galvo, hand-eye) that must not inherit the camera calibration's error.
#include <filesystem>

#include "core/camera/camera_model.h"
#include "core/io/calibration_file.h"

namespace stria::test {

inline void writeTrueCameraCalibration(const std::filesystem::path& file,
                                       const CameraModel& truth) {
  RigCalibration c;
  CameraSection cam;
  cam.model = truth;
  c.camera = cam;
  writeCalibration(file, c);
}

}  // namespace stria::test
