#pragma once
// The session's captures and their trash: one table of capture kinds, one list of image types,
// and one way to delete to SESSION/trash/ and undo it, for every kind (the wizards' Delete and
// Undo, the camera wizard's Start over, the hand-eye mount drawing).
//
// Deleting never destroys anything: the capture moves to SESSION/trash/<folder>/ under a free
// name (NAME, NAME_1, NAME_2, ...), and the move is undone by moving it back.
#include <filesystem>
#include <string>
#include <vector>

namespace stria {

enum class CaptureKind { Camera, HandEye, Galvo, Laser, Scan };

struct CaptureKindInfo {
  CaptureKind value;
  const char* name;    // "camera", "handeye", "galvo", "laser", "scan"
  const char* folder;  // the session folder it lives in (docs/session-layout.md)
  // A capture is a folder of its own (galvo, laser, scan poses) rather than the files in the
  // kind's folder that share a stem (an image and its pose file).
  bool folder_per_capture;
};

const std::vector<CaptureKindInfo>& captureKinds();
const CaptureKindInfo& captureKind(CaptureKind kind);

// png, jpg, jpeg, tif, tiff, bmp, any case: what every capture listing accepts as an image.
bool isImageFile(const std::filesystem::path& file);
// The images directly in `dir`, in name order; empty when `dir` does not exist.
std::vector<std::filesystem::path> imagesIn(const std::filesystem::path& dir);

struct TrashMove {
  std::filesystem::path from, to;
};

// One delete, as undo needs it.
struct TrashedCapture {
  std::vector<TrashMove> moves;
  // Where the capture's image went (the first moved file that is an image), or its folder.
  std::filesystem::path trashed() const;
};

// Moves capture `name` of `kind` to the trash. Throws std::runtime_error naming the capture when
// it does not exist and naming the file when a move fails.
TrashedCapture moveCaptureToTrash(const std::filesystem::path& session, CaptureKind kind,
                                  const std::string& name);
// Moves one file of the session (e.g. handeye/tool_board.yaml) to the trash, keeping its place
// below the session (trash/handeye/tool_board.yaml).
TrashedCapture moveFileToTrash(const std::filesystem::path& session,
                               const std::filesystem::path& file);
// Undo: moves everything back. Throws std::runtime_error when something is in the way (nothing
// is moved then) or a move fails.
void restoreFromTrash(const TrashedCapture& trashed);

}  // namespace stria
