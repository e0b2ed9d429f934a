#pragma once
// What the hand-eye wizard's pages share: the choices of the setup page, the captures, and the
// last solve. The wizard owns one; each page reads and writes the parts it is about.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/handeye/problem.h"
#include "core/ops/calibrate_handeye.h"
#include "core/ops/handeye_captures.h"

namespace stria::gui {

struct HandEyeWizardState {
  // Setup page.
  handeye::Setup setup = handeye::Setup::EyeToHand;
  std::filesystem::path session;
  std::filesystem::path tool_board;  // the mount drawing in the session; empty: no tool frame
  // Capture page.
  std::vector<ops::HandEyeCapture> captures;
  // Solve page: the last solve and the method to save (a handeye::methods() name).
  std::optional<ops::CalibrateHandEyeResult> result;  // in memory until the results page saves
  std::string method = "refined";
  // Results page.
  bool saved = false;
};

}  // namespace stria::gui
