#pragma once
// Galvo calibration (paper 3.1, Eq. 1-4; DESIGN "The method" steps 2-3): laser planes per voltage
// -> galvo axis and frame -> phi(U) -> nonlinear least-squares refinement over all stripe points.
//
// Paper model, exactly as the paper: per-voltage plane fits; axis direction = the unit vector most
// orthogonal to all plane normals (smallest right singular vector of the stacked normals);
// x_w = axis; y_w = the normal at u0 orthogonalised against x_w; z_w = x_w x y_w; origin = the
// point of the axis nearest (least squares) to all planes, constrained to the camera's oyz plane
// x_c = 0 (the paper) or, when the axis is within 15 deg of parallel to that plane, to the plane
// through the camera centre perpendicular to the axis (the point nearest the camera centre);
// phi_i per voltage; phi(U) fitted linear (or quadratic); then Ceres refines the axis direction,
// the axis position, the frame roll and the phi coefficients by minimising the point-to-plane
// distances of all inlier stripe points.
//
// Galvo jitter: a galvo does not repeat its angle exactly. A plain point fit would mistake that
// per-command angle error for geometry (it bends the axis to follow it, which multiplies the plane
// angle errors several times). So the refinement carries one small angle eta_i per voltage
// as a random effect, eta_i ~ N(0, s^2), with s estimated beforehand from the scatter of the
// measured plane angles about the fitted phi(U) less what the plane fits' own angle noise explains
// (method of moments; reported as phi_jitter_rad). With s = 0 this is the plain point fit. The
// eta_i are nuisance parameters: the model is phi(U) alone. Note that jitter limits any galvo
// model: phi(U) is known only as well as n jittered samples average (for a linear phi about
// s sqrt(1/n + (U - mean U)^2 / Sxx) rad, times the working distance in mm).
//
// Conventions and gauge (see galvo_model.h): u0 = the calibrated voltage nearest the middle of
// the voltage range; c0 = 0 (y_w is the model's normal at u0, the frame roll is estimated
// instead); x_w is oriented so that phi grows with the voltage; z_w points from the axis to the
// stripes seen at u0 (the beam direction). The origin's position along the axis is a pure
// convention (nothing depends on it) and is re-applied after the refinement.
//
// Mirror model: the planes of a physical galvo whose mirror surface is e mm off the rotation axis
// (rho = 2 e cos(beta - phi/2), see galvo_model.h), fitted by Ceres over all points from the
// refined paper model. Parameterisation without gauge freedom: the paper model's parameters plus
// e. The incidence (beta, options.mirror_angle_rad) and a possible offset of the laser fan from
// the axis are NOT estimated: over a scan of a few tens of degrees they trade almost exactly
// against the axis position (the plane family they produce differs by ~e phi^3 / 48, under a
// micrometre), so estimating them is ill-conditioned. A wrong beta therefore shifts the fitted
// axis by up to ~e but leaves the planes as accurate; e is the mirror offset only if beta is right
// and the fan contains the axis.
//
// Which model explains the data: compare rms_mm (training; the mirror model nests the paper
// model, so it is practically never worse) and, above all, holdout_rms_mm (voltages the model was
// not fitted to).
// The result of a Mirror calibration also carries the paper model's figures (paper_*).
#include <limits>
#include <string>
#include <vector>

#include "core/galvo/galvo_model.h"
#include "core/galvo/laser_plane.h"
#include "core/geometry/progress.h"

namespace stria {

struct GalvoCalibrationOptions {
  GalvoModelType model = GalvoModelType::Paper;
  bool quadratic_phi = false;
  double inlier_threshold_mm = 0.5;  // RANSAC threshold of the per-voltage plane fits
  // Validation: hold out the k-th, 2k-th, ... voltage (in voltage order; never the lowest or
  // highest) and fit once without them. 0 = leave-one-voltage-out over every interior voltage.
  // 1 is invalid (it would hold out everything).
  int holdout_every = 0;
  double mirror_angle_rad = 0.785398163397;  // beta (45 deg), held fixed; Mirror model only
  double robust_loss_mm = 0;  // Huber scale of the refinement; 0 = plain least squares
  bool model_jitter = true;   // per-voltage random angle in the refinement (see above)
  int max_iterations = 100;   // of each Ceres refinement
  void check() const;         // throws std::invalid_argument naming the bad field
};

struct GalvoCalibration {
  GalvoModel model;
  std::vector<LaserPlaneFit> planes;      // per voltage used, in input order
  std::vector<double> phi_residuals_rad;  // per voltage used: measured plane's phi - model phi(U)
  std::vector<double> plane_rms_mm;       // per voltage used: final model, RMS over its inliers
  // Voltages whose stripe points define no plane (LaserPlaneDataError, or RANSAC found none),
  // skipped: the reason, starting with the voltage ("voltage -4.825 V: after outlier rejection,
  // the plane is supported by stripe points from only 1 board pose; at least 2 are needed").
  std::vector<std::string> skipped_voltages;
  double rms_mm = 0;  // final model, all inlier points of all voltages
  // Inlier points of held-out voltages against models fitted without them (NaN when there are
  // too few voltages to hold any out).
  double holdout_rms_mm = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> holdout_voltages;  // the voltages that were held out
  // The refined paper model's figures on the same data (equal to the above for a Paper fit).
  double paper_rms_mm = 0;
  double paper_holdout_rms_mm = std::numeric_limits<double>::quiet_NaN();
  double normal_spread_rad = 0;  // RMS angle of the plane normals about their mean (scan extent)
  // Scatter of the per-voltage beam angles about phi(U) beyond plane-fit noise (1 sigma, rad): the
  // galvo's non-repeatability AND every board-pose error, which dominates on a good galvo (the
  // paper rig: 6.8 mdeg reported for a galvo of 1 mdeg), so it bounds the galvo's own from above;
  // a phi(U) of too low a degree shows up here too. 0 when there are too few voltages to tell or
  // the scatter is all plane-fit noise. JSON phi_jitter_rad (name kept for scripts).
  double phi_jitter_rad = 0;
};

// A voltage whose stripe points do not define a plane (fewer than 2 board poses before or after
// outlier rejection, stripes on one line, no RANSAC plane) is skipped and listed in
// skipped_voltages; the calibration goes on while the model's minimum number of voltages remains.
// Throws std::invalid_argument for bad options or observations (fewer than 2 voltages, fewer than
// the model needs: paper 2 / 3 with quadratic phi, mirror one more, given or left after the skips,
// the message then lists the skipped voltages and why; a voltage given twice; malformed points;
// ...), std::runtime_error when the data do not
// define a galvo (all planes parallel; normals that do not share one perpendicular axis),
// Cancelled when `progress` returns false.
GalvoCalibration calibrateGalvo(const std::vector<LaserPlaneObservation>& observations,
                                const GalvoCalibrationOptions& options,
                                const Progress& progress = {});

// Signed distance (mm) of every point of every observation (all points, outliers included), in
// order, to model.planeAt(observation.voltage).
std::vector<double> pointPlaneResiduals(const GalvoModel& model,
                                        const std::vector<LaserPlaneObservation>& observations);

}  // namespace stria
