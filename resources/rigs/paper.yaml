%YAML:1.0
---
# Stria virtual rig shaped like the paper's cell (Xie et al., Acta Optica Sinica 36(10), 2016):
# a camera ~900 mm above a 500 x 400 mm field, a line laser swept by a galvo mirror 250 mm to
# the camera's side, and a 6-axis robot beside it holding the calibration board.
# Units: mm and degrees in this file. Poses: xyz_mm and abc_deg (KUKA A B C = ZYX intrinsic).
# Every field is documented in docs/rig-file.md.
format_version: 1
name: paper
camera:
  width: 1280
  height: 1024
  fx: 2268.5
  fy: 2268.5
  cx: 645.3
  cy: 508.6
  dist: [-0.118, 0.171, 0.00042, -0.00031, 0.0]   # k1 k2 p1 p2 k3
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
  # Mirror axis along the camera's y, 250 mm baseline along the camera's x; at 0 V the beam
  # leaves towards the field centre.
  T_cam_galvo: {xyz_mm: [250.0, 0.0, 0.0], abc_deg: [90.0, 0.0, -105.52]}
  mirror_offset_mm: 2.0
  angle_at_zero_deg: 45.0
  deg_per_volt: 1.5
  voltage_min: -5.0
  voltage_max: 5.0
  angle_jitter_deg: 0.001
laser:
  origin_galvo_mm: [0.0, 0.0, -60.0]
  direction_galvo: [0.0, 0.0, 1.0]
  sheet_sigma_mm: 0.6
  power: 1.2
board:
  spec: "chessboard:11x8:25"
  margin_mm: 15.0
  white_albedo: 0.85
  black_albedo: 0.06
objects:
  - {name: table, type: plane, size_mm: [1000.0, 800.0], albedo: 0.3,
     pose: {xyz_mm: [750.0, 0.0, 0.0], abc_deg: [0.0, 0.0, 0.0]}}
  - {name: prism, type: prism, width_mm: 60.0, height_mm: 40.0, length_mm: 80.0, albedo: 0.7,
     pose: {xyz_mm: [760.0, 20.0, 0.0], abc_deg: [25.0, 0.0, 0.0]}}
robot:
  orientation_convention: kuka-abc
  repeatability_mm: 0.02
  # The arm: a robot description (resources/robots/paper-arm.yaml, docs/robots.md), including its
  # settling after each move.
  model: paper-arm
  # The arm's true geometry differs from the nominal table by these [da_mm, dalpha_deg, dd_mm,
  # dtheta_deg]: about 0.2 mm RMS absolute flange error over the workspace.
  dh_error:
    - [0.0440, 0.0055, -0.0550, 0.0066]
    - [-0.0660, -0.0044, 0.0275, -0.0055]
    - [0.0550, 0.0066, -0.0330, 0.0044]
    - [-0.0275, -0.0055, 0.0660, -0.0066]
    - [0.0330, 0.0044, -0.0220, 0.0055]
    - [-0.0220, -0.0033, 0.0440, -0.0044]
  home_joints_deg: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  # A 150 mm pointer tool along the flange axis; the board on a bracket beside it, its face
  # (the -z side of the board frame) towards the flange's -z, i.e. up when the tool points down.
  T_flange_tool: {xyz_mm: [0.0, 0.0, 150.0], abc_deg: [0.0, 0.0, 0.0]}
  T_tool_board: {xyz_mm: [75.0, -87.5, -120.0], abc_deg: [0.0, 0.0, 0.0]}
  board_mount_error: {xyz_mm: [0.08, -0.05, 0.06], abc_deg: [0.03, -0.02, 0.04]}
  # What the mount drawing states about its own accuracy (1 sigma per axis); the error above is
  # one draw from it. Stria adds it to the tool's covariance (stria calibrate handeye
  # --tool-board-sigma).
  board_mount_tolerance: {xyz_mm: 0.06, abc_deg: 0.03}
