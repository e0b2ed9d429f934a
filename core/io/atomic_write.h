#pragma once
// Atomic file writes (temp file in the same folder, fsync, rename) and checked YAML opening.
// A reader never sees a half-written file: it sees the old content or the new one.
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <string_view>

namespace stria {

// Writes `content` to `path` atomically: creates the parent folders, writes a temp file next to
// `path`, fsyncs it, renames it over `path` (replacing an existing file, keeping its permissions)
// and fsyncs the folder. A symlink at `path` is followed (its target is replaced). On failure
// the temp file is removed and std::runtime_error names the path and the reason.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

// Encodes `image` with cv::imencode by the extension of `path` (.png, .jpg, .tif, ...) and writes
// it atomically. 16-bit images must go to .png or .tif/.tiff (lossless, 16-bit capable).
// Throws std::invalid_argument for an empty image / unsuitable extension, std::runtime_error when
// encoding or writing fails.
void writeImageAtomic(const std::filesystem::path& path, const cv::Mat& image);

// Lets `fill` write into an in-memory YAML cv::FileStorage (doubles come out at full precision,
// classic locale), then writes the text atomically to `path`. cv::Exception from `fill` is
// rethrown as std::runtime_error naming the path.
void writeYamlAtomic(const std::filesystem::path& path,
                     const std::function<void(cv::FileStorage&)>& fill);

// Opens a YAML file for reading. Throws std::runtime_error naming the file when it is missing,
// a folder, unreadable, empty, binary (NUL bytes), not parseable YAML (with the line number), or
// has no map of keys at the top level. Files without the "%YAML:1.0" header (plain YAML, e.g.
// ROS camera_info) are accepted. OpenCV's YAML subset applies: continuation lines of a flow
// sequence must be indented deeper than their key. A file whose text starts with '{' is read as
// JSON (cv::FileStorage's JSON), so every YAML reader also takes the JSON form of its file.
cv::FileStorage openYamlForRead(const std::filesystem::path& path);

}  // namespace stria
