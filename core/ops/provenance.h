#pragma once
// Recording what a calibration step computed its section from (core/io/provenance.h): the steps
// call these when they build a section, so the CLI and the GUI record the same things.
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/calibration_file.h"
#include "core/io/provenance.h"
#include "core/ops/calibrate_camera.h"
#include "core/ops/calibrate_handeye.h"

namespace stria::ops {

// A provenance stamped now with this Stria's version, the method and its options.
Provenance newProvenance(std::string method, std::string options);

// Records the session folder (absolute) and the hash of every file under `session/subfolder`
// (recursively, in name order; paths relative to the session). A missing subfolder records the
// session only. Throws std::runtime_error naming a file that cannot be read.
void recordSessionCaptures(Provenance& p, const std::filesystem::path& session,
                           const std::string& subfolder);

// Records these files with their hashes, relative to `session` when inside it (`session` may be
// empty: the paths as given).
void recordCaptureFiles(Provenance& p, const std::filesystem::path& session,
                        const std::vector<std::filesystem::path>& files);

// Records `section` of `calib` (its current content hash) as an input; nothing when `calib` has
// no such section.
void recordInputSection(Provenance& p, const RigCalibration& calib, const std::string& section);

// The camera section's provenance: Zhang's method, the board and flags, the images used (and
// their session when they are in one's camera/ folder).
Provenance cameraProvenance(const CalibrateCameraOptions& options,
                            const std::vector<std::string>& used_files);

// Stamps the hand-eye section of `out` (just solved, e.g. by withHandEyeResult) with its
// provenance: its method, `options`, the camera section the board poses were measured with
// (nullptr when solved from pose pairs alone), the session's handeye/ captures or the pairs
// file. With `with_tool` the tool section (solved with it) is stamped too, its input the
// hand-eye section. Nothing when `out` has no hand-eye section.
void stampHandEyeProvenance(RigCalibration& out, const CameraSection* camera,
                            const std::filesystem::path& session,
                            const std::filesystem::path& pairs_file, const std::string& options,
                            bool with_tool);

// ops::calibrateHandEye, then its output file's hand-eye (and tool) sections stamped with their
// provenance (the camera section of --calib on the session route, the session's captures or the
// pairs file) and written again (atomically).
CalibrateHandEyeResult calibrateHandEyeWithProvenance(const CalibrateHandEyeOptions& options,
                                                      const Progress& progress = {});

}  // namespace stria::ops
