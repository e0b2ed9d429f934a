#pragma once
// Point cloud files:
//  * PLY, binary little-endian: vertex element with float x y z intensity quality; comments
//    carry the organized width / height, the units (mm) and the coordinate frame.
//  * PCD v0.7, binary: FIELDS x y z intensity quality, organized WIDTH x HEIGHT.
//  * ASCII XYZ (export only): "x y z intensity" per valid point.
// Writes are atomic. Readers accept what the writers write (and unorganized PLY/PCD with the
// same fields, read as one row) and reject anything else naming the file.
#include <filesystem>

#include "core/scan/cloud.h"

namespace stria {

void writePly(const std::filesystem::path& file, const OrganizedCloud& cloud);
OrganizedCloud readPly(const std::filesystem::path& file);
void writePcd(const std::filesystem::path& file, const OrganizedCloud& cloud);
OrganizedCloud readPcd(const std::filesystem::path& file);
void writeXyz(const std::filesystem::path& file, const OrganizedCloud& cloud);

// By extension: .ply, .pcd, .xyz (write only).
void writeCloud(const std::filesystem::path& file, const OrganizedCloud& cloud);
OrganizedCloud readCloud(const std::filesystem::path& file);

}  // namespace stria
