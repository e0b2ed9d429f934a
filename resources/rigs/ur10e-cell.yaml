%YAML:1.0
---
# Stria virtual rig: a UR10e cell. The sensor of the paper's cell on another camera (1440 x 1080,
# a 1.6 MP sensor with a longer lens), a galvo with another gain and range (1.0 deg/V over
# +-8 V, a 300 mm baseline), a finer board, and a UR10e (resources/robots/ur10e.yaml) whose
# true geometry differs from UR's nominal table by about 0.3 mm, with a 200 mm tool.
# Units: mm and degrees in this file. Poses: xyz_mm and abc_deg (KUKA A B C = ZYX intrinsic).
# Every field is documented in docs/rig-file.md.
format_version: 1
name: ur10e-cell
camera:
  width: 1440
  height: 1080
  fx: 2575.3
  fy: 2574.1
  cx: 731.8
  cy: 528.2
  dist: [-0.061, 0.094, -0.00051, 0.00037, 0.0]   # k1 k2 p1 p2 k3
  bit_depth: 8
  read_noise_dn: 2.0
  full_well_electrons: 10000.0
  blur_sigma_px: 0.7
  exposure: 1.0
  white_level: 0.8
  black_level_dn: 4.0
  ambient: 0.15
  edge_samples: 12
  # Camera 901 mm from the field centre (750, 0, 0), looking down at it from 22.9 deg off vertical.
  T_base_cam: {xyz_mm: [750.0, -350.0, 830.0], abc_deg: [0.0, 0.0, -157.134]}
galvo:
  # Mirror axis along the camera's y, 300 mm baseline along the camera's x; at 0 V the beam
  # leaves towards the field centre.
  T_cam_galvo: {xyz_mm: [300.0, 0.0, 0.0], abc_deg: [90.0, 0.0, -108.6]}
  mirror_offset_mm: 2.0
  angle_at_zero_deg: 45.0
  deg_per_volt: 1.0
  voltage_min: -8.0
  voltage_max: 8.0
  angle_jitter_deg: 0.001
laser:
  origin_galvo_mm: [0.0, 0.0, -60.0]
  direction_galvo: [0.0, 0.0, 1.0]
  sheet_sigma_mm: 0.6
  power: 1.2
board:
  spec: "chessboard:13x10:20"
  margin_mm: 15.0
  white_albedo: 0.85
  black_albedo: 0.06
objects:
  - {name: table, type: plane, size_mm: [1000.0, 800.0], albedo: 0.3,
     pose: {xyz_mm: [750.0, 0.0, 0.0], abc_deg: [0.0, 0.0, 0.0]}}
  - {name: prism, type: prism, width_mm: 60.0, height_mm: 40.0, length_mm: 80.0, albedo: 0.7,
     pose: {xyz_mm: [760.0, 20.0, 0.0], abc_deg: [25.0, 0.0, 0.0]}}
robot:
  repeatability_mm: 0.03
  # The arm: UR's nominal UR10e table (resources/robots/ur10e.yaml, docs/robots.md); the
  # orientation convention (rotation vector), home pose and settling come from it.
  model: ur10e
  # The real arm differs from the nominal table by these [da_mm, dalpha_deg, dd_mm, dtheta_deg].
  dh_error:
    - [-0.0520, 0.0061, 0.0710, -0.0048]
    - [0.0830, -0.0052, -0.0390, 0.0069]
    - [-0.0610, 0.0047, 0.0450, -0.0058]
    - [0.0380, -0.0066, -0.0720, 0.0051]
    - [-0.0450, 0.0039, 0.0280, -0.0062]
    - [0.0290, -0.0044, -0.0510, 0.0037]
  # A 200 mm tool along the flange axis; the board on a bracket beside it.
  T_flange_tool: {xyz_mm: [0.0, 0.0, 200.0], abc_deg: [0.0, 0.0, 0.0]}
  T_tool_board: {xyz_mm: [80.0, -100.0, -150.0], abc_deg: [0.0, 0.0, 0.0]}
  board_mount_error: {xyz_mm: [-0.06, 0.07, -0.05], abc_deg: [-0.04, 0.03, 0.02]}
  # What the mount drawing states about its own accuracy (1 sigma per axis); the error above is
  # one draw from it. Stria adds it to the tool's covariance (stria calibrate handeye
  # --tool-board-sigma).
  board_mount_tolerance: {xyz_mm: 0.06, abc_deg: 0.03}
