#include "app/cli/commands.h"

namespace stria::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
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
       "                  [--galvo-model paper|mirror|auto]\n"
       "                  [--no-positioning] [--no-loo] [--error-budget] [--work DIR] [--json]\n"
       "\n"
       "Renders a session from the virtual rig (default: the built-in paper rig), then from the\n"
       "rendered images only: calibrates the camera, the galvo's laser planes, the hand-eye and\n"
       "tool frame, scans the rig's objects; then runs the paper's positioning experiments\n"
       "(Tables 1 and 2: the prism at 6 places, and at one place with 6 tool orientations: scan,\n"
       "locate the vertex, plan the flange pose) with a touch test on the virtual robot; and\n"
       "prints estimated against true values with errors.\n"
       "\n"
       "  --rig FILE        rig file (docs/rig-file.md); default the built-in paper rig\n"
       "  --seed N          random seed for poses and noise (default 1); same seed, same images\n"
       "  --views N         camera-calibration views (default 20)\n"
       "  --galvo-poses N   galvo board poses (default 4; 0 skips galvo and scan)\n"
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
       "                    vision_position_mm, error_mm, touch_error_mm}], touch_error_mm (the\n"
       "                    largest), summary {max_error_mm, mean_error_mm, ...};\n"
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
       "  --rig FILE           rig file; default the built-in paper rig\n"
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
       "                        circles:COLSxROWS:SPACING_MM, acircles:COLSxROWS:SPACING_MM\n"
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
       "                             [--model paper|mirror|auto] [--quadratic] [--inlier-mm X]\n"
       "                             [--min-peak DN] [--model-jitter] [--json]\n"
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
       "  --min-peak DN    stripe peak above background (default 30)\n"
       "  --model-jitter   give each voltage its own random angle in the refinement (for galvos\n"
       "                   whose repeatability dominates the plane-fit noise)\n"
       "  --json           model, axis_dir, axis_point_mm, phi_coeffs, u0, voltages,\n"
       "                   plane_rms_mm, rms_mm, holdout_rms_mm, comparison, skipped_*\n",
       runCalibrateGalvo},
      {"calibrate handeye", "hand-eye (T_base_cam, board on the flange) and tool frame, jointly",
       "usage: stria calibrate handeye (--session DIR --calib CALIB.yaml | --pairs FILE)\n"
       "                 [--setup eye-to-hand|eye-in-hand] [--method linear|shah|li|refined]\n"
       "                 [--tool-board FILE] [--robust] --out CALIB.yaml [--json]\n"
       "\n"
       "Solves X * A_i = B_i * Y (paper Eq. 6) with A_i = T_cam_board_i, B_i = T_base_flange_i.\n"
       "Eye-to-hand (board on the tool, camera fixed): X = T_base_cam, Y = T_flange_board.\n"
       "Eye-in-hand (camera on the flange, board fixed): X = T_flange_cam, Y = T_base_board.\n"
       "Runs every method on the same input: the paper's two-step linear solution, OpenCV's\n"
       "SHAH and LI, and the refinement (corner reprojection over all views with a session;\n"
       "maximum likelihood over both poses' noise with a pairs file). With the board-on-tool\n"
       "drawing the tool frame T_flange_tool = T_flange_board * inverse(T_tool_board) (Eq. 11)\n"
       "is saved too. Checks every pose pair for consistency (rotation angle and screw pitch)\n"
       "and refuses degenerate motion.\n"
       "\n"
       "  --session DIR     session with handeye/pose_NNN.png + .yaml (flange pose files)\n"
       "  --calib FILE      calibration file with the camera section (with --session)\n"
       "  --pairs FILE      pose-pairs file (YAML or JSON; docs/handeye.md)\n"
       "  --setup S         eye-to-hand (default, or the pairs file's) or eye-in-hand\n"
       "  --method M        which result is saved (default refined); all are reported\n"
       "  --tool-board FILE board-on-tool drawing (docs/handeye.md); default\n"
       "                    DIR/handeye/tool_board.yaml when present\n"
       "  --robust          Huber loss in the refinement (a few bad corners or poses)\n"
       "  --out FILE        calibration file to write (may equal --calib)\n"
       "  --json            setup, method, X, Y (16 numbers each, row-major, mm), methods {name:\n"
       "                    {X, Y, rot_deg, trans_mm}}, std {X, Y: {trans_mm, rot_deg}},\n"
       "                    inconsistent_pairs, inconsistent_poses, residuals, T_flange_tool\n",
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
       "                    (16 numbers), planes [{role, normal, d_mm, rms_mm, inliers}]\n",
       runLocate},
      {"move", "flange pose that puts the tool on a target (and move the robot)",
       "usage: stria move --calib CALIB.yaml (--target FILE | --vertex x,y,z [--frame cam|base])\n"
       "                  --orientation CONV:a,b,c|target [--robot virtual|ur://HOST] [--yes]\n"
       "                  [--joint-speed DEG_S] [--rig RIG.yaml]\n"
       "                  [--workspace x0,y0,z0,x1,y1,z1] [--dry-run] [--json]\n"
       "\n"
       "T_base_flange = T_base_cam * T_cam_tool * inverse(T_flange_tool) (paper Eq. 12-13),\n"
       "checked with the robot's nominal kinematics (joint limits, reach) before anything moves.\n"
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
       "  --joint-speed S   joint speed in deg/s (default 10; capped at the 30 deg/s limit)\n"
       "  --rig FILE        the robot's kinematics (nominal DH table); default the built-in rig\n"
       "  --workspace BOX   refuse flange positions outside this box (base frame, mm)\n"
       "  --dry-run         plan only, even with --robot\n"
       "  --json            T_base_flange (16 numbers), flange_pose {convention, values},\n"
       "                    T_base_tool, target_base_mm, joints_deg, orientation, executed\n",
       runMove},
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
       "                  [--direction rows|cols|auto] [--min-peak DN] [--json]\n"
       "\n"
       "Extracts the stripe of every frame of DIR/scan/NAME (default: the first sweep),\n"
       "triangulates it with the calibrated laser plane of the frame's voltage (Eq. 4) and\n"
       "writes an organized cloud: one row per frame, one column per image line, NaN where\n"
       "there is no point. --frame base puts it in the robot base with the calibration's\n"
       "hand-eye result (eye-to-hand).\n"
       "JSON: points, valid_points, frames, width, height, frame, seconds,\n"
       "frames_per_second, out.\n",
       runScan},
      {"bench scan", "measure scan processing speed (frames in memory to cloud)",
       "usage: stria bench scan [--frames N] [--json]\n"
       "\n"
       "1280x1024 Mono8 frames with one stripe, already in memory, through extraction and\n"
       "triangulation into the organized cloud on all cores. JSON: fps, width, height,\n"
       "frames, threads, valid_fraction.\n",
       runBenchScan},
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
       "                          [--seed N] [--no-noise] [--board-off] [--json]\n"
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
       "  --json            print the endpoints as one JSON line: {rig, camera, camera_address,\n"
       "                    galvo, robot_host, rtde_port, secondary_port, pid}\n",
       runVirtualCell},
  };
  return table;
}

}  // namespace stria::cli
