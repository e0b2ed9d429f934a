// The wizards call the in-memory operations (core/ops solveGalvo, solveHandEye): no scratch
// calibration files. Run with a read-only working directory and an empty TMPDIR, the galvo and
// hand-eye wizards solve and save, and nothing is written anywhere but the session folder and
// the project's calibration file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <QTest>
#include <cstdlib>
#include <set>

#include "app/gui/wizards/galvo_solve_page.h"
#include "app/gui/wizards/galvo_wizard.h"
#include "app/gui/wizards/handeye_solve_page.h"
#include "app/gui/wizards/handeye_wizard.h"
#include "app/gui/workbench.h"
#include "core/io/calibration_file.h"
#include "core/ops/simulate.h"
#include "core/sim/rig.h"
#include "gui/gui_test_support.h"
#include "support/test_support.h"
#include "support/true_camera.h"

namespace stria::gui {
namespace {
namespace fs = std::filesystem;
using stria::test::waitUntil;

// Every file below `dir`, except below `skip` (relative paths).
std::set<std::string> filesBelow(const fs::path& dir, const fs::path& skip = {}) {
  std::set<std::string> out;
  if (!fs::is_directory(dir)) return out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator();
       ++it) {
    if (!skip.empty() && it->path() == skip) {
      it.disable_recursion_pending();
      continue;
    }
    out.insert(fs::relative(it->path(), dir).string());
  }
  return out;
}

// Changes the working directory and TMPDIR for the test's lifetime.
class Sandbox {
 public:
  Sandbox(const fs::path& cwd, const fs::path& tmp) : old_cwd_(fs::current_path()) {
    if (const char* t = std::getenv("TMPDIR")) old_tmp_ = t;
    setenv("TMPDIR", tmp.c_str(), 1);
    fs::current_path(cwd);
  }
  ~Sandbox() {
    fs::current_path(old_cwd_);
    if (old_tmp_.empty())
      unsetenv("TMPDIR");
    else
      setenv("TMPDIR", old_tmp_.c_str(), 1);
  }

 private:
  fs::path old_cwd_;
  std::string old_tmp_;
};

TEST(NoScratchFiles, WizardsWriteOnlyIntoTheSessionAndTheCalibrationFile) {
  test::TempDir root("stria-no-scratch");
  const sim::Rig rig = sim::builtinPaperRig();
  const fs::path session = root / "session", calib = root / "calib.yaml";
  ops::SimulateOptions so;
  so.rig = rig;
  so.out_dir = session;
  so.camera_views = 0;
  so.galvo_poses = 4;
  so.galvo_voltages = 7;
  so.handeye_poses = 8;
  so.scan_steps = 0;
  ops::simulate(so);
  test::writeTrueCameraCalibration(calib, rig.camera.model);
  const fs::path cwd = root / "readonly_cwd", tmp = root / "tmp";
  fs::create_directories(cwd);
  fs::create_directories(tmp);
  // Read-only for a normal user; root may still write, so the listing below is the check.
  fs::permissions(cwd, fs::perms::owner_read | fs::perms::owner_exec);
  const std::set<std::string> before = filesBelow(root.path(), session);

  Workbench workbench;
  workbench.setSessionDir(session);
  workbench.setCalibrationFile(calib);
  {
    Sandbox sandbox(cwd, tmp);
    GalvoWizard galvo(workbench);
    galvo.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&galvo));
    galvo.next();  // capture page: the poses on disk
    galvo.next();  // solve
    ASSERT_TRUE(waitUntil([&] { return !galvo.busy(); }, 120000));
    ASSERT_TRUE(galvo.lastResult()) << galvo.solvePage()->statusText().toStdString();
    galvo.next();
    galvo.save();
    EXPECT_TRUE(galvo.saved());
    galvo.close();

    HandEyeWizard handeye(workbench);
    handeye.show();
    handeye.next();
    ASSERT_TRUE(waitUntil([&] { return !handeye.isBusy(); }, 60000));
    handeye.next();
    ASSERT_TRUE(waitUntil([&] { return !handeye.isSolving(); }, 90000));
    ASSERT_TRUE(handeye.result()) << handeye.solvePage()->statusText().toStdString();
    handeye.next();
    handeye.save();
    EXPECT_TRUE(handeye.saved());
    handeye.close();
  }
  fs::permissions(cwd, fs::perms::owner_all);

  // Both sections reached the project's file.
  const RigCalibration saved = readCalibration(calib);
  EXPECT_TRUE(saved.camera);
  EXPECT_TRUE(saved.galvo);
  EXPECT_TRUE(saved.handeye);
  // Nothing else was written: not in the working directory, not in TMPDIR, not beside the
  // session (the listing skips the session folder; calib.yaml existed before).
  EXPECT_TRUE(filesBelow(cwd).empty());
  EXPECT_TRUE(filesBelow(tmp).empty());
  EXPECT_EQ(filesBelow(root.path(), session), before);
}

}  // namespace
}  // namespace stria::gui
