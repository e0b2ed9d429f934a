#pragma once
// Camera intrinsics in the formats other tools read:
//  * OpenCV sample style YAML (samples/cpp/calibration.cpp): camera_matrix and
//    distortion_coefficients as opencv-matrix, image_width, image_height, avg_reprojection_error.
//  * ROS camera_info YAML (camera_calibration_parsers): plain YAML, plumb_bob distortion.
// These layouts are defined by those tools, so they carry no Stria format_version.
// Readers throw std::runtime_error naming the file and the key; writers throw
// std::invalid_argument for an unusable model (CameraModel::check()) and write atomically.
#include "core/camera/camera_model.h"

#include <filesystem>
#include <string>

namespace stria {

// `avg_reprojection_error` (pixels) must be finite and >= 0.
void writeOpenCvCameraYaml(const std::filesystem::path& path, const CameraModel& model,
                           double avg_reprojection_error);
// Requires camera_matrix (3x3, no skew, last row 0 0 1), distortion_coefficients (4, 5 or more
// entries; past k3 must be zero), image_width, image_height; other keys are ignored. When
// `avg_reprojection_error` is given it receives that key's value, or NaN when absent.
CameraModel readOpenCvCameraYaml(const std::filesystem::path& path,
                                 double* avg_reprojection_error = nullptr);

// Writes image_width, image_height, camera_name, camera_matrix, distortion_model: plumb_bob,
// distortion_coefficients (1x5), rectification_matrix (identity) and projection_matrix
// [fx 0 cx 0; 0 fy cy 0; 0 0 1 0]. `camera_name` must not contain control characters.
void writeRosCameraInfo(const std::filesystem::path& path, const CameraModel& model,
                        const std::string& camera_name);
// Reads image size, camera_matrix and distortion_coefficients (0, 4 or 5 entries; more only if
// zero); rejects distortion_model other than plumb_bob. rectification_matrix and
// projection_matrix are not read. `camera_name`, when given, receives that key ("" if absent).
CameraModel readRosCameraInfo(const std::filesystem::path& path,
                              std::string* camera_name = nullptr);

}  // namespace stria
