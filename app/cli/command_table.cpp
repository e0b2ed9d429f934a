#include "app/cli/commands.h"

#include <deque>
#include <string>

#include "core/galvo/galvo_model.h"
#include "core/geometry/named_table.h"
#include "core/handeye/methods.h"
#include "core/handeye/problem.h"

namespace stria::cli {
namespace {

// The help names the product's lists through placeholders filled from their tables
// (core/geometry/named_table.h), so a new hand-eye method or galvo model shows up here without
// an edit.
const char* withProductLists(const char* text) {
  static std::deque<std::string> expanded;  // stable addresses for the table's const char*
  std::string s = text;
  const std::pair<const char*, std::string> lists[] = {
      {"{handeye_methods}", tableNames(handeye::methods())},
      {"{handeye_setups}", tableNames(handeye::setups())},
      {"{galvo_models}", tableNames(galvoModelTypes())},
  };
  bool changed = false;
  for (const auto& [key, names] : lists)
    for (size_t at; (at = s.find(key)) != std::string::npos; changed = true)
      s.replace(at, std::string(key).size(), names);
  if (!changed) return text;
  expanded.push_back(std::move(s));
  return expanded.back().c_str();
}

std::vector<Command> withProductLists(std::vector<Command> table) {
  for (Command& c : table) c.help = withProductLists(c.help);
  return table;
}

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> table = withProductLists({
      {"gui", "start the workbench (the default when stria runs without arguments on a desktop)",
       "usage: stria gui [--rig RIG.yaml] [--project FILE.stria] [--session DIR]\n"
       "                 [--language en|zh_CN|system] [--tour DIR]\n"
       "\n"
       "Starts the workbench on the virtual rig (default: the built-in paper rig): live view, 3D\n"
       "view, calibration wizards (camera, galvo, hand-eye + tool), scan, locate, teach by\n"
       "clicking and the robot panel. Needs an X display; headless: xvfb-run -a stria gui ...\n"
       "\n"
       "  --rig FILE        rig file for the virtual devices (docs/rig-file.md)\n"
       "  --project FILE    project to open (File > Save project writes one)\n"
       "  --session DIR     session folder for captures (default ~/Stria/sessions/<time>)\n"
       "  --language L      en, zh_CN or system (remembered for the next start)\n"
       "  --tour DIR        open each main screen and wizard page, perform its step on the\n"
       "                    virtual rig, save one PNG per screen to DIR, then quit (exit 1 when\n"
       "                    a step fails); captures go to DIR/session\n",
       runGui},
      {"demo", "run the method on the virtual rig and report its accuracy against the truth",
       "usage: stria demo [--rig RIG.yaml] [--seed N] [--views N] [--galvo-poses N]\n"
       "                  [--galvo-voltages N] [--scan-steps N] [--handeye-poses N]\n"
       "                  [--galvo-model {galvo_models}|auto]\n"
       "                  [--no-positioning] [--no-loo] [--error-budget] [--work DIR] [--json]\n"
       "\n"
       "Renders a session from the virtual rig (default: the built-in paper rig), then from the\n"
       "rendered images only: calibrates the camera, the galvo's laser planes, the hand-eye and\n"
       "tool frame, scans the rig's objects; then runs the paper's positioning experiments\n"
       "(Tables 1 and 2: the prism at 6 places, and at one place with 6 tool orientations: scan,\n"
       "locate the vertex, plan the flange pose) with a touch test on the virtual robot; and\n"
       "prints estimated against true values with errors.\n"
       "\n"
       "  --rig FILE|NAME   rig file (docs/rig-file.md) or a built-in rig: paper (default),\n"
       "                    wide12, ur10e-cell, fixed-laser\n"
       "  --seed N          random seed for poses and noise (default 1); same seed, same images\n"
       "  --views N         camera-calibration views (default 20)\n"
       "  --galvo-poses N   galvo board poses (default 4; 0 skips galvo and scan); with a\n"
       "                    fixed laser (galvo: none) the laser set's poses, then the laser\n"
       "                    plane and three plain plates are scored instead of galvo and scan\n"
       "  --galvo-voltages N voltages per galvo board pose (default 11)\n"
       "  --scan-steps N    scan frames (default 400; 0 skips the scan)\n"
       "  --handeye-poses N hand-eye robot poses (default 20; 0 skips hand-eye and positioning)\n"
       "  --no-positioning  skip the positioning experiments\n"
       "  --no-loo          skip the camera's leave-one-out check (20 extra solves)\n"
       "  --error-budget    run everything 7 times: as is, then with each error source off\n"
       "                    (image noise, blur, galvo jitter, robot repeatability, robot\n"
       "                    kinematic error, board mount error); prints what each contributes\n"
       "  --galvo-model M   paper, mirror or auto (default: the one that explains held-out\n"
       "                    voltages better)\n"
       "  --work DIR        where the session, calibration and cloud go (empty or new; default\n"
       "                    a new folder under the temp dir, printed and kept)\n"
       "  --json            one JSON object on stdout: rig, seed, session, calibration,\n"
       "                    camera {true, estimated, rms_px, loo_rms_px, views_used, errors},\n"
       "                    galvo {model, rms_mm, holdout_rms_mm, comparison,\n"
       "                    calibrated_voltages, between_voltages}, scan {frames, points,\n"
       "                    valid_points, frames_per_second, cloud, plate}, handeye {methods,\n"
       "                    std, tool_error_mm}, multi_position and multi_angle [{case,\n"
       "                    target_position_mm, robot_orientation_deg, theoretical_position_mm,\n"
       "                    vision_position_mm, error_mm, touch_error_mm, predicted_error_mm,\n"
       "                    predicted_error_largest}], touch_error_mm (the largest), summary\n"
       "                    {max_error_mm, mean_error_mm, ..., prediction_ratio (RMS over the\n"
       "                    cases of error_mm / predicted_error_mm), predicted_cases};\n"
       "                    with --error-budget: error_budget [{switched_off, max_error_mm,\n"
       "                    mean_error_mm, mean_touch_error_mm, mean_change_mm}]\n",
       runDemo},
      {"simulate", "render a session folder (images, robot poses, ground truth) from a rig",
       "usage: stria simulate --out DIR [--rig RIG.yaml] [--seed N] [--views N]\n"
       "                      [--galvo-poses N] [--galvo-voltages N] [--handeye-poses N]\n"
       "                      [--scan-steps N] [--no-noise] [--json]\n"
       "\n"
       "Writes a session folder (docs/session-layout.md) as the real cell would be captured:\n"
       "camera/view_NNN.png with the board held by the robot at varied poses and\n"
       "camera/view_NNN.yaml with the flange pose as the controller reports it; galvo/pose_NNN/\n"
       "with a laser-off image and one laser-on image per voltage; handeye/pose_NNN.png + .yaml\n"
       "with the board on the tool turned about varied axes, handeye/pairs.yaml (the same poses\n"
       "as a pose-pairs file) and handeye/tool_board.yaml (the mount drawing); scan/scan_000/ with "
       "a sweep\n"
       "of the rig's objects; session.yaml; and ground_truth.yaml (for tests and reports).\n"
       "\n"
       "  --out DIR            new or empty folder for the session\n"
       "  --rig FILE|NAME      rig file or built-in rig (paper, wide12, ur10e-cell,\n"
       "                       fixed-laser); default the built-in paper rig\n"
       "  --seed N             random seed (default 1); same seed, same images\n"
       "  --views N            camera-calibration views (default 20; 0 skips)\n"
       "  --galvo-poses N      board poses of the galvo set (default 4; 0 skips)\n"
       "  --galvo-voltages N   voltages per board pose, over the rig's range (default 11)\n"
       "  --handeye-poses N    robot poses of the hand-eye set (default 20; 0 skips)\n"
       "  --scan-steps N       frames of the scan sweep (default 400; 0 skips)\n"
       "  --no-noise           no sensor noise, robot repeatability or galvo jitter (blur stays)\n"
       "  --json               print {session, camera_views, galvo_images, handeye_poses,\n"
       "                       scan_frames, seconds,\n"
       "                       rig, seed}\n",
       runSimulate},
      {"calibrate camera", "calibrate camera intrinsics from board images",
       "usage: stria calibrate camera --board SPEC --images FILE... --out CALIB.yaml\n"
       "                              [--fix-aspect-ratio] [--zero-tangent] [--k3]\n"
       "                              [--fix-principal-point] [--detector auto|sb|classic]\n"
       "                              [--cross-validate] [--exclude-outliers] [--json]\n"
       "\n"
       "  --board SPEC          chessboard:COLSxROWS:SQUARE_MM (inner corners),\n"
       "                        circles:COLSxROWS:SPACING_MM, acircles:COLSxROWS:SPACING_MM,\n"
       "                        charuco:COLSxROWS:SQUARE_MM:MARKER_MM:DICT (squares; views\n"
       "                        that see part of the board count; docs/boards.md)\n"
       "  --images FILE...      image files or quoted globs ('dir/*.png')\n"
       "  --out CALIB.yaml      rig calibration file; its camera section is (re)written and\n"
       "                        other sections are kept\n"
       "  --fix-aspect-ratio    fx = fy\n"
       "  --zero-tangent        p1 = p2 = 0\n"
       "  --k3                  estimate k3 (default k3 = 0)\n"
       "  --fix-principal-point cx, cy at the image centre\n"
       "  --detector D          chessboard detector: auto (sector-based, falls back to classic +\n"
       "                        cornerSubPix), sb, classic\n"
       "  --cross-validate      leave-one-out: calibrate without each view, fit only its pose,\n"
       "                        report its reprojection RMS (loo_rms_px)\n"
       "  --exclude-outliers    re-solve without views whose RMS is over 3x the median\n"
       "  --json                one JSON object: rms_px, fx, fy, cx, cy, dist, std_*, views_used,\n"
       "                        views_rejected, per_view_rms_px, outliers, coverage, loo_rms_px\n",
       runCalibrateCamera},
      {"export camera", "write the camera part of a calibration as OpenCV YAML or ROS camera_info",
       "usage: stria export camera --calib CALIB.yaml --format opencv|ros --out FILE\n"
       "                           [--camera-name NAME]\n"
       "\n"
       "  --format opencv   OpenCV sample style: camera_matrix, distortion_coefficients,\n"
       "                    image_width, image_height, avg_reprojection_error\n"
       "  --format ros      ROS camera_info YAML (plumb_bob); --camera-name sets camera_name\n",
       runExportCamera},
      {"import camera", "put a camera from OpenCV YAML or ROS camera_info into a calibration file",
       "usage: stria import camera --from FILE --format opencv|ros --out CALIB.yaml\n"
       "\n"
       "Writes the camera section of CALIB.yaml (created if absent; its other sections are\n"
       "kept).\n",
       runImportCamera},
      {"calibrate galvo", "calibrate the galvo's laser planes from a session's galvo captures",
       "usage: stria calibrate galvo --calib CALIB.yaml --session DIR --out CALIB.yaml\n"
       "                             [--model {galvo_models}|auto] [--quadratic] [--inlier-mm X]\n"
       "                             [--min-peak DN] [--model-jitter]\n"
       "                             [--channel red|green|blue|gray|auto] [--json]\n"
       "\n"
       "For every board pose in DIR/galvo/: the board pose from the laser-off image, stripe\n"
       "centres on the board from each laser-on image (minus the laser-off image), camera rays\n"
       "intersected with the board plane, a robust plane per voltage; then the galvo frame and\n"
       "phi(U) as in the paper, refined over all stripe points. Both models are fitted and\n"
       "compared; the chosen one goes into the galvo section of --out.\n"
       "\n"
       "  --calib FILE     calibration file with a camera section\n"
       "  --session DIR    session folder (docs/session-layout.md)\n"
       "  --out FILE       calibration file to write (may be the same as --calib)\n"
       "  --model M        paper: all planes through one axis (default); mirror: the fan\n"
       "                   reflected by a mirror whose surface is offset from its axis; auto:\n"
       "                   whichever explains held-out voltages better\n"
       "  --quadratic      phi(U) quadratic instead of linear\n"
       "  --inlier-mm X    RANSAC inlier threshold of the plane fits (default 0.5)\n"
       "  --min-peak DN    stripe peak above background (default 30; raised to 6 noise\n"
       "                   sigmas of each image, so 12-bit noise never passes for a stripe)\n"
       "  --model-jitter   give each voltage its own random angle in the refinement (for galvos\n"
       "                   whose repeatability dominates the plane-fit noise)\n"
       "  --channel C      colour images: the channel carrying the laser, or gray (weighted\n"
       "                   sum); auto (default) picks, per board pose, the channel where the\n"
       "                   laser-on image exceeds the laser-off image most; mono images are\n"
       "                   used as they are\n"
       "  --json           model, axis_dir, axis_point_mm, phi_coeffs, u0, voltages,\n"
       "                   plane_rms_mm, rms_mm, holdout_rms_mm, comparison, skipped_*, channels\n",
       runCalibrateGalvo},
      {"calibrate laser", "calibrate a fixed line laser's plane (no galvo) from a session",
       "usage: stria calibrate laser --calib CALIB.yaml --session DIR --out CALIB.yaml\n"
       "                             [--inlier-mm X] [--min-peak DN]\n"
       "                             [--channel red|green|blue|gray|auto] [--json]\n"
       "\n"
       "One laser plane from m >= 2 board poses, each a laser-off and a laser-on image: the\n"
       "board pose from the laser-off image, stripe centres on the board from the laser-on\n"
       "image (minus the laser-off image), camera rays intersected with the board plane, one\n"
       "robust plane through the points of all poses. Reads DIR/laser/pose_NNN/capture.yaml\n"
       "(one laser-on image per pose), or DIR/galvo/ when all its images are at one voltage.\n"
       "Saved in the laser section of --out; `stria scan` then triangulates with this plane.\n"
       "\n"
       "  --calib FILE     calibration file with a camera section\n"
       "  --session DIR    session folder (docs/session-layout.md)\n"
       "  --out FILE       calibration file to write (may be the same as --calib)\n"
       "  --inlier-mm X    RANSAC inlier threshold of the plane fit (default 0.5)\n"
       "  --min-peak DN    stripe peak above background (default 30; raised to 6 noise\n"
       "                   sigmas of each image, so 12-bit noise never passes for a stripe)\n"
       "  --channel C      colour images: the laser's channel, gray, or auto (default: the\n"
       "                   channel where the laser-on image exceeds the laser-off image most)\n"
       "  --json           plane {normal, d_mm (n . x = d_mm), frame: cam}, rms_mm,\n"
       "                   std_angle_deg, std_offset_mm, poses_used, points, inliers, source,\n"
       "                   channels, skipped_poses\n",
       runCalibrateLaser},
      {"calibrate handeye", "hand-eye (T_base_cam, board on the flange) and tool frame, jointly",
       "usage: stria calibrate handeye (--session DIR --calib CALIB.yaml | --pairs FILE)\n"
       "                 [--setup {handeye_setups}] [--method {handeye_methods}]\n"
       "                 [--tool-board FILE] [--tool-board-sigma MM,DEG] [--robust]\n"
       "                 [--cross-validate] --out CALIB.yaml [--json]\n"
       "\n"
       "Solves X * A_i = B_i * Y (paper Eq. 6) with A_i = T_cam_board_i, B_i = T_base_flange_i.\n"
       "Eye-to-hand (board on the tool, camera fixed): X = T_base_cam, Y = T_flange_board.\n"
       "Eye-in-hand (camera on the flange, board fixed): X = T_flange_cam, Y = T_base_board.\n"
       "Runs every method on the same input: the paper's two-step linear solution, OpenCV's\n"
       "SHAH and LI, and the refinement (corner reprojection over all views with a session;\n"
       "maximum likelihood over both poses' noise with a pairs file). With the board-on-tool\n"
       "drawing the tool frame T_flange_tool = T_flange_board * inverse(T_tool_board) (Eq. 11)\n"
       "is saved too. Checks every pose pair for consistency (rotation angle and screw pitch)\n"
       "and refuses degenerate motion. Pose files as people write them: rotations within 1e-3\n"
       "of orthonormal are re-orthonormalized (the largest correction is logged), translations\n"
       "that look like metres in a file that says mm (or the reverse) are reported; when the\n"
       "pairs do not fit, the usual mistakes (camera or robot poses inverted, metres vs mm,\n"
       "eye-in-hand vs eye-to-hand) are tried and the one that fits is named.\n"
       "\n"
       "  --session DIR     session with handeye/pose_NNN.png + .yaml (flange pose files)\n"
       "  --calib FILE      calibration file with the camera section (with --session)\n"
       "  --pairs FILE      pose-pairs file (YAML or JSON; docs/handeye.md)\n"
       "  --setup S         eye-to-hand (default, or the pairs file's) or eye-in-hand\n"
       "  --method M        which result is saved (default refined); all are reported\n"
       "  --tool-board FILE board-on-tool drawing (docs/handeye.md); default\n"
       "                    DIR/handeye/tool_board.yaml when present\n"
       "  --tool-board-sigma MM,DEG  the drawing's stated accuracy, 1 sigma per axis; added to\n"
       "                    the tool's covariance (default none: the drawing taken as exact)\n"
       "  --robust          Huber loss in the refinement (a few bad corners or poses)\n"
       "  --cross-validate  leave-one-pose-out: each pose's board pose (and corners) predicted\n"
       "                    from the others' X and Y; names poses the others do not predict\n"
       "  --out FILE        calibration file to write (may equal --calib)\n"
       "  --json            setup, method, X, Y (16 numbers each, row-major, mm), methods {name:\n"
       "                    {X, Y, rot_deg, trans_mm}}, std {X, Y, tool: {trans_mm, rot_deg}}\n"
       "                    (from the refinement's covariance, which holds the image and the\n"
       "                    robot pose noise), noise {image_px, robot_rot_deg, robot_trans_mm}\n"
       "                    (estimated from the data),\n"
       "                    inconsistent_pairs, inconsistent_poses, residuals, T_flange_tool,\n"
       "                    rotation_corrections_max, unit_warning, likely_mistake {name, fix,\n"
       "                    message, residual_before_mm, residual_after_mm, rot_before_deg,\n"
       "                    rot_after_deg, also_fits}; with --cross-validate cross_validation\n"
       "                    {rms_px, trans_mm, rot_deg (means over the folds), X_std_mm,\n"
       "                    X_std_deg, Y_std_mm, Y_std_deg (jackknife), outlier_poses,\n"
       "                    per_pose [{name, trans_mm, rot_deg, reproj_px}]}\n",
       runCalibrateHandEye},
      {"locate", "find the target (prism vertex or picked point) in a scanned cloud",
       "usage: stria locate --cloud CLOUD [--calib CALIB.yaml] [--target prism|point]\n"
       "                    [--prism W,H,L] [--point x,y,z] [--radius MM] [--out TARGET.yaml]\n"
       "                    [--json]\n"
       "\n"
       "prism: segments planes, finds the convex corner where the two slanted faces and an end\n"
       "face of a triangular prism of the given size meet, and intersects them. point: a local\n"
       "plane fit around a picked point gives the point on the surface and its normal. The\n"
       "target frame's z is the outward surface normal.\n"
       "\n"
       "  --cloud FILE      PLY or PCD from `stria scan` (cam or base frame)\n"
       "  --calib FILE      calibration with a hand-eye section: the target in base too\n"
       "  --prism W,H,L     prism base width, height and length in mm (default 60,40,80)\n"
       "  --point x,y,z     the picked point (in the cloud's frame), for --target point\n"
       "  --radius MM       neighbourhood of the local plane fit (default 5)\n"
       "  --out FILE        target file for `stria move --target`\n"
       "  --json            target, vertex_cam_mm, vertex_base_mm, T_cam_target, T_base_target\n"
       "                    (16 numbers), planes [{role, normal, d_mm, rms_mm, inliers}],\n"
       "                    predicted_error_mm (the target's expected error in base from the\n"
       "                    calibration's covariances, 1 sigma, 3D; null without them, with\n"
       "                    predicted_error_reason), predicted_error_largest (camera,\n"
       "                    laser_planes, handeye), predicted_error_contributions {source: mm}\n",
       runLocate},
      {"move", "flange pose that puts the tool on a target (and move the robot)",
       "usage: stria move --calib CALIB.yaml (--target FILE | --vertex x,y,z [--frame cam|base])\n"
       "                  --orientation CONV:a,b,c|target [--robot virtual|ur://HOST] [--yes]\n"
       "                  [--robot-model NAME|FILE] [--joint-speed DEG_S] [--rig RIG.yaml]\n"
       "                  [--workspace x0,y0,z0,x1,y1,z1] [--settle S] [--arrival-mm MM]\n"
       "                  [--arrival-deg DEG] [--dry-run] [--allow-stale] [--json]\n"
       "\n"
       "T_base_flange = T_base_cam * T_cam_tool * inverse(T_flange_tool) (paper Eq. 12-13),\n"
       "checked with the robot's kinematics (joint limits, reach) before anything moves: a real\n"
       "robot's own (its controller's calibrated table), never the rig file's. The move goes\n"
       "through the motion executor: it waits until the arm stands still and checks arrival.\n"
       "\n"
       "  --target FILE     from `stria locate --out`\n"
       "  --vertex x,y,z    a target point in mm, in --frame cam (default) or base\n"
       "  --orientation O   flange orientation in base as the pendant shows it, e.g.\n"
       "                    kuka-abc:0,0,180 (degrees; fanuc-wpr, zyz, quat-wxyz, rotvec), or\n"
       "                    'target': the tool's z into the surface along the target's normal\n"
       "  --robot virtual   execute on the virtual robot (default: plan only)\n"
       "  --robot ur://HOST[:RTDE_PORT[:SECONDARY_PORT]]\n"
       "                    a Universal Robots controller (or stria virtual-cell): plan from its\n"
       "                    current joints and, with --yes, move there (joint move)\n"
       "  --yes             confirm the motion of a real robot (refused without it)\n"
       "  --robot-model M   a robot description (built-in: paper-arm, ur3 ... ur30; or a file):\n"
       "                    for a UR, planned with only when its controller sends no kinematics,\n"
       "                    and checked against them when it does; for the virtual robot, its arm\n"
       "  --joint-speed S   joint speed in deg/s (default 10; capped at the 30 deg/s limit)\n"
       "  --rig FILE        the virtual rig (its arm plans dry runs and drives --robot virtual)\n"
       "  --workspace BOX   refuse flange positions outside this box (base frame, mm)\n"
       "  --dry-run         plan only, even with --robot\n"
       "  --allow-stale     plan and move even when a section of CALIB.yaml is stale (computed\n"
       "                    from a section that changed since, `stria status`); refused without\n"
       "                    it, naming the section and why\n"
       "  --settle S        wait at least S s after the move before checking arrival (0.2)\n"
       "  --arrival-mm MM, --arrival-deg DEG\n"
       "                    arrival tolerance, commanded vs reported flange (0.1 mm, 0.01 deg)\n"
       "  --json            T_base_flange (16 numbers), flange_pose {convention, values},\n"
       "                    T_base_tool, target_base_mm, joints_deg, orientation, executed,\n"
       "                    kinematics_source; after a move reported_T_base_flange,\n"
       "                    arrival_error_mm, arrival_error_deg, settle_s, motion_s;\n"
       "                    predicted_error_mm (the planned flange position's expected error,\n"
       "                    1 sigma, 3D: camera, laser_planes, handeye, tool, robot; a --frame\n"
       "                    base vertex only tool and robot; null with predicted_error_reason\n"
       "                    when a covariance is missing), predicted_error_largest,\n"
       "                    predicted_error_contributions\n",
       runMove},
      {"status", "where the calibration chain stands: each step done, stale or still to do",
       "usage: stria status --calib CALIB.yaml [--session DIR] [--json]\n"
       "\n"
       "The chain camera -> laser_planes (galvo or fixed laser) -> handeye_tool -> scan ->\n"
       "locate -> move. A calibration step is not_done (no section), done, stale (a section it\n"
       "was computed from changed since: its provenance records that section's content hash),\n"
       "unknown (a section written without provenance) or failed (CALIB.yaml unreadable). scan,\n"
       "locate and move come from DIR: scan is done with a cloud in DIR/clouds/, locate with a\n"
       "target*.yaml or targets.json in DIR (or DIR/targets/); each is stale when older than\n"
       "what it was made from. Nothing records a move: it is not_done, ready when its inputs\n"
       "are. A missing CALIB.yaml is a chain with nothing done.\n"
       "\n"
       "  --session DIR     the session folder (without it scan and locate are not_done)\n"
       "  --json            {calib, session, next, steps: [{name, state (not_done|done|stale|\n"
       "                    failed|unknown), computed_at, inputs, reason (stale, failed,\n"
       "                    unknown), note, ready, figure {name, value}, detail, sections:\n"
       "                    [{name, state, hash, computed_at, reason, recorded_inputs:\n"
       "                    [{section, hash}]}]}]}\n",
       runStatus},
      {"extract-stripe", "sub-pixel laser stripe centres of one image",
       "usage: stria extract-stripe --image IMG [--method steger|gravity]\n"
       "                            [--direction rows|cols|auto] [--sigma PX] [--min-peak DN]\n"
       "                            [--json]\n"
       "\n"
       "  --method M      steger (Hessian, default) or gravity (grey centroid)\n"
       "  --direction D   rows: one centre per image row (a vertical stripe); cols; auto\n"
       "  --sigma PX      expected stripe profile sigma (default 2)\n"
       "  --min-peak DN   peak above the local background (default 30)\n"
       "  --json          {count, direction, rejected_candidates, border_rejected,\n"
       "                  points: [{u, v, width, peak, quality}]}\n",
       runExtractStripe},
      {"bench stripe", "measure stripe extraction speed against a reference and the memory limit",
       "usage: stria bench stripe [--width W] [--height H] [--seconds S] [--json]\n"
       "\n"
       "Times Stria's Steger extractor, a straightforward full-frame Hessian (OpenCV filters)\n"
       "and a plain per-pixel max on a generated Mono8 frame (default 2048x1536) with one\n"
       "stripe, single thread. JSON: fps, reference_fps, ratio, limit_fps, width, height.\n",
       runBenchStripe},
      {"scan", "turn a session's scan sweep into an organized point cloud",
       "usage: stria scan --calib CALIB.yaml --session DIR --out CLOUD.(ply|pcd|xyz)\n"
       "                  [--scan NAME] [--frame cam|base] [--method steger|gravity]\n"
       "                  [--direction rows|cols|auto] [--min-peak DN]\n"
       "                  [--channel red|green|blue|gray|auto] [--json]\n"
       "\n"
       "Extracts the stripe of every frame of DIR/scan/NAME (default: the first sweep),\n"
       "triangulates it with the calibrated laser plane of the frame's voltage (Eq. 4; with a\n"
       "fixed laser's calibration, `stria calibrate laser`, its one plane for every frame) and\n"
       "writes an organized cloud: one row per frame, one column per image line, NaN where\n"
       "there is no point. --frame base puts it in the robot base with the calibration's\n"
       "hand-eye result (eye-to-hand). Colour frames: --channel picks the laser's channel or\n"
       "gray (weighted sum); auto (default) takes the channel where the first frame exceeds\n"
       "the sweep's laser-off frame most (a sweep without one needs the channel given).\n"
       "JSON: points, valid_points, frames, channel, width, height, frame, seconds,\n"
       "frames_per_second, out.\n",
       runScan},
      {"bench scan", "measure scan processing speed (frames in memory to cloud)",
       "usage: stria bench scan [--frames N] [--json]\n"
       "\n"
       "1280x1024 Mono8 frames with one stripe, already in memory, through extraction and\n"
       "triangulation into the organized cloud on all cores. JSON: fps, width, height,\n"
       "frames, threads, valid_fraction.\n",
       runBenchScan},
      {"bench detect", "measure board detection speed against OpenCV's classic detector",
       "usage: stria bench detect [--images N] [--json]\n"
       "\n"
       "Renders N views (default 8) of a 28x17 inner-corner chessboard at 1928x1208 on the\n"
       "virtual camera and times Stria's default detector and OpenCV's classic\n"
       "findChessboardCorners + cornerSubPix on the same images, one image at a time (each\n"
       "image three times, alternating, the fastest run of each counted).\n"
       "JSON: images, seconds_per_image, reference_seconds_per_image, ratio (Stria / OpenCV),\n"
       "found, reference_found, rms_px, reference_rms_px (against the true corners), method,\n"
       "board, width, height.\n",
       runBenchDetect},
      {"bench render", "measure the virtual camera's rendering speed (frames/s)",
       "usage: stria bench render [--rig NAME|FILE] [--frames N] [--threads T] [--json]\n"
       "\n"
       "Renders the rig's camera frame (default: the paper rig, 1280x1024) of the board at\n"
       "750 mm over the rig's table and prism, with blur and noise, N times (default 10) on T\n"
       "threads (default 2) and on one thread, the board alone, and that frame's floor: one\n"
       "ray-plane intersection and one shade per pixel (no edges, blur or noise). The fastest\n"
       "run of each counts. JSON: fps (board + table + prism, T threads), board_fps,\n"
       "fps_1_thread, limit_fps (the floor, T threads), ratio (fps / limit_fps), width, height,\n"
       "threads, frames, rig, frame_cpu_ms and frame_cpu_ms_1_thread (CPU time of one frame, all\n"
       "threads), limit_cpu_ms, load_average (other work on the machine lowers the frames/s).\n",
       runBenchRender},
      {"bench handeye", "is the hand-eye covariance honest? actual error / predicted sigma",
       "usage: stria bench handeye [--rig NAME|FILE] [--seeds N] [--first-seed S] [--views V]\n"
       "                           [--poses P] [--work DIR] [--json]\n"
       "\n"
       "For N seeds (default 20) of the virtual rig: simulates V camera views (default 10) and P\n"
       "hand-eye stations (default 15), calibrates the camera and the hand-eye + tool from the\n"
       "rendered images, and compares each seed's actual error (against the rig's truth) with\n"
       "the 1-sigma the refinement's covariance predicts, sqrt(trace) of the 3x3 block. RMS over\n"
       "the seeds of actual / predicted: ~1 for an honest covariance. The tool is also scored\n"
       "against what the true mount and the drawing give (the calibration's own share: the\n"
       "drawing's error is in no data). JSON: rig, seeds [{seed, X_rot_error_deg,\n"
       "X_rot_sigma_deg, X_trans_error_mm, X_trans_sigma_mm, tool_trans_error_mm,\n"
       "tool_calibration_trans_error_mm, tool_trans_sigma_mm, sigma_px, robot_rot_deg,\n"
       "robot_trans_mm}], ratio_X_rot, ratio_X_trans, ratio_tool_trans, ratio_tool_calibration,\n"
       "views, poses, seconds. About 10-20 s a seed on 2 cores.\n",
       runBenchHandEye},
      {"camera list", "list the cameras Aravis (GigE Vision, USB3 Vision) and V4L2 see",
       "usage: stria camera list [--json]\n"
       "\n"
       "  --json   {cameras: [{id, backend, vendor, model, serial, address, protocol}], count};\n"
       "           id is what --device takes\n",
       runCameraList},
      {"camera grab", "grab frames from a camera into a folder",
       "usage: stria camera grab --device ID --count N --out DIR [--exposure-us X] [--gain-db G]\n"
       "                         [--pixel-format Mono8|Mono12|Mono16] [--trigger "
       "free-run|software]\n"
       "                         [--packet-size BYTES] [--json]\n"
       "\n"
       "  --device ID      aravis:<device id | IP | serial> (a bare id means Aravis),\n"
       "                   v4l2:/dev/videoN, or folder:DIR (replay); see stria camera list\n"
       "  --count N        frames to grab (default 10)\n"
       "  --out DIR        frame_NNNN.png and frames.yaml (timestamps, ids, exposure); frames\n"
       "                   grabbed before an error stay there\n"
       "  --trigger T      free-run (default: the camera's frame rate) or software (one exposure\n"
       "                   per frame)\n"
       "  --packet-size B  GigE packet size (default: negotiated)\n"
       "  --json           {frames, dropped, fps, width, height, pixel_format, seconds, device, "
       "out}\n",
       runCameraGrab},
      {"bench acquisition",
       "frames/s from a camera through Stria's acquisition + stripe extraction",
       "usage: stria bench acquisition --device ID [--width W] [--height H] [--frame-rate HZ]\n"
       "                               [--seconds S] [--rounds N] [--no-reference] [--json]\n"
       "\n"
       "Streams from the Aravis camera ID (free run at HZ, default 100, W x H default 1280x1024)\n"
       "for S seconds (default 5), extracting the stripe of every frame; then runs Aravis's own\n"
       "arv-camera-test-0.8 on the same camera with the same size, rate and packet size for\n"
       "comparison. The two take turns N times (default 3); medians are reported.\n"
       "  --json   {fps, reference_fps, ratio, fps_samples, reference_fps_samples, rounds,\n"
       "           requested_fps, frames, dropped,\n"
       "           stripe_points_per_frame, width, height, reference_command}\n",
       runBenchAcquisition},
      {"virtual-cell", "serve the virtual rig over the real device protocols (camera, galvo, UR)",
       "usage: stria virtual-cell [--rig RIG.yaml] [--interface lo] [--galvo-port P]\n"
       "                          [--rtde-port P] [--secondary-port P] [--camera-serial S]\n"
       "                          [--seed N] [--no-noise] [--board-off]\n"
       "                          [--robot-model NAME|FILE] [--tcp-offset x,y,z,rx,ry,rz]\n"
       "                          [--no-kinematics-info] [--json]\n"
       "\n"
       "Serves the rig's camera as a GigE Vision camera (Aravis fake-camera protocol; each frame\n"
       "renders the current board or object pose, galvo voltage and laser state), the galvo and\n"
       "laser over the line protocol (docs/galvo-laser-protocol.md) on TCP, and the robot as a\n"
       "Universal Robots controller (RTDE + secondary interface, docs/ur-backend.md). Prints the\n"
       "endpoints and runs until SIGINT / SIGTERM or 'quit' on stdin. Operator actions on stdin:\n"
       "'board on', 'board off' (the calibration board on the tool), 'status'.\n"
       "\n"
       "  --interface I     network interface or IPv4 address for the camera (default lo); one\n"
       "                    GigE Vision camera per interface (UDP 3956)\n"
       "  --galvo-port P    galvo/laser TCP port (default 5020; 0 = any free port)\n"
       "  --rtde-port P     UR RTDE port (default 30004; 0 = any free port)\n"
       "  --secondary-port P UR secondary interface port (default 30002; 0 = any free port)\n"
       "  --no-noise        no sensor noise, robot repeatability or galvo jitter\n"
       "  --board-off       start with the board removed from the tool\n"
       "  --robot-model M   serve this arm instead of the rig's (built-in: `stria robot models`,\n"
       "                    or a robot description file); its true kinematics are the model plus\n"
       "                    the rig's DH error; the controller reports it and sends its table\n"
       "  --tcp-offset T    the controller's active TCP in the flange frame, mm and rotation\n"
       "                    vector in rad (default 0,0,0,0,0,0)\n"
       "  --no-kinematics-info  a controller that sends no kinematics (UR software before 3.6)\n"
       "  --json            print the endpoints as one JSON line: {rig, camera, camera_address,\n"
       "                    galvo, robot_host, rtde_port, secondary_port, robot_model, pid}\n",
       runVirtualCell},
      {"robot info", "what a robot controller says about its arm: model, kinematics, TCP",
       "usage: stria robot info --robot ur://HOST[:RTDE_PORT[:SECONDARY_PORT]]\n"
       "                        [--robot-model NAME|FILE] [--json]\n"
       "\n"
       "Connects (nothing moves) and prints the model the controller reports, the kinematics "
       "Stria\n"
       "plans with and where they come from (controller: its calibrated DH table; builtin:NAME or\n"
       "file:PATH: the --robot-model given, when the controller sends none), the active TCP "
       "offset,\n"
       "the joints and the flange pose (docs/robots.md).\n"
       "\n"
       "  --robot-model M   a robot description to check the controller against (or to plan with\n"
       "                    when it sends no kinematics)\n"
       "  --json            {model, kinematics_source, dh: [{a_mm, alpha_deg, d_mm,\n"
       "                    theta_offset_deg, limits_deg}], tcp_offset (mm, rotation vector rad),\n"
       "                    joints_deg, T_base_flange (16 numbers), controller_version, mode}\n",
       runRobotInfo},
      {"capture camera", "capture camera views along the wizard's view plan (real or virtual)",
       "usage: stria capture camera --devices virtual|FILE --session DIR [--plan N]\n"
       "                            [--board SPEC] [--rig RIG.yaml] [--seed N] [--json]\n"
       "\n"
       "Probes how the board on the robot moves in the image (six small moves from where the\n"
       "robot is), plans N views that cover the image with tilted boards, moves to each through\n"
       "the motion executor and captures camera/view_NNN.png + .yaml (the camera wizard's plan).\n"
       "The board must be in full view at the start; on the virtual rig it is presented first.\n"
       "\n"
       "  --devices D   'virtual' (the rig in process) or a devices file (camera, galvo, robot,\n"
       "                robot_model; core/devices/device_config_file.h)\n"
       "  --plan N      views to plan (default 12)\n"
       "  --board SPEC  the board (default: the rig's with --devices virtual)\n"
       "  --json        {session, planned, captured: [names], skipped: [reasons], views}\n",
       runCaptureCamera},
      {"capture handeye", "capture hand-eye poses along the wizard's pose plan (real or virtual)",
       "usage: stria capture handeye --devices virtual|FILE --session DIR --calib CALIB.yaml\n"
       "                             [--plan N] [--setup {handeye_setups}] [--board SPEC]\n"
       "                             [--rig RIG.yaml] [--seed N] [--json]\n"
       "\n"
       "Three probe stations around the current pose, a linear estimate from their captures, then\n"
       "the rest planned to keep the board in view; handeye/pose_NNN.png + .yaml at each, the arm\n"
       "settled. CALIB.yaml gives the camera (to measure the board for the estimate).\n"
       "\n"
       "  --plan N      poses in all (default 12, at least 4)\n"
       "  --json        {session, planned, captured, skipped, poses}\n",
       runCaptureHandEye},
      {"capture galvo", "capture galvo board poses at all voltages (real or virtual)",
       "usage: stria capture galvo --devices virtual|FILE --session DIR [--poses K]\n"
       "                           [--voltages N] [--from V] [--to V] [--laser-exposure F]\n"
       "                           [--calib CALIB.yaml] [--board SPEC] [--rig RIG.yaml]\n"
       "                           [--seed N] [--json]\n"
       "\n"
       "With --calib (the camera) and no --from/--to, a coarse sweep on the first board pose "
       "finds\n"
       "the voltages whose stripe crosses the board, as the wizard does; they are then used.\n"
       "Per board pose: galvo/pose_NNN/ with the laser-off image (the arm settled) and one laser\n"
       "image per voltage (the galvo wizard's defaults: 11 voltages from -5 to 5 V, laser images\n"
       "at 0.5 of the exposure). On the virtual rig the robot presents K board poses at varied\n"
       "distances and tilts (default 4); with real devices each call captures the board where it\n"
       "is (move it between calls).\n"
       "\n"
       "  --json        {session, poses: [folders], voltages, stripe_range: [from, to] or null}\n",
       runCaptureGalvo},
      {"capture scan", "capture a scan sweep (real or virtual)",
       "usage: stria capture scan --devices virtual|FILE --session DIR [--steps N] [--from V]\n"
       "                          [--to V] [--name NAME] [--fixed-exposure] [--rig RIG.yaml]\n"
       "                          [--seed N] [--json]\n"
       "\n"
       "A galvo sweep to scan/NAME/frame_NNNN.png + scan.yaml (+ laser_off.png), auto exposure\n"
       "for the surface first (unless --fixed-exposure). On the virtual rig the board is taken\n"
       "off the tool and the robot parked out of view first.\n"
       "\n"
       "  --steps N     frames (default 400); --from/--to: volts (default -5 / 5)\n"
       "  --json        {session, folder, frames}\n",
       runCaptureScan},
      {"robot models", "the built-in robot descriptions",
       "usage: stria robot models [--json]\n"
       "\n"
       "  --json            [{name, description, vendor, orientation_convention, dh}]\n",
       runRobotModels},
  });
  return table;
}

}  // namespace stria::cli
