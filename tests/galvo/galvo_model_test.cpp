#include "core/galvo/galvo_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/galvo/calibrate_galvo.h"
#include "tests/galvo/galvo_synth.h"

namespace stria {
namespace {

using test::kDeg;
using test::SynthGalvo;

GalvoModel simpleModel() {
  GalvoModel m;
  m.T_cam_galvo.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  m.T_cam_galvo.translation() = Eigen::Vector3d(250, 10, -5);
  m.u0 = 0.5;
  m.phi_coeffs = {0.01, 0.05, 0.001};
  return m;
}

TEST(GalvoModel, PhiPolynomial) {
  const GalvoModel m = simpleModel();
  EXPECT_DOUBLE_EQ(m.phi(0.5), 0.01);
  EXPECT_DOUBLE_EQ(m.phi(2.5), 0.01 + 0.05 * 2 + 0.001 * 4);
}

TEST(GalvoModel, PaperPlanesContainTheAxis) {
  const GalvoModel m = simpleModel();
  for (double u : {-5.0, 0.0, 3.3}) {
    const Plane p = m.planeAt(u);
    EXPECT_NEAR(p.normal.norm(), 1, 1e-12);
    for (double t : {-100.0, 0.0, 400.0}) {
      const Eigen::Vector3d on_axis = m.T_cam_galvo * Eigen::Vector3d(t, 0, 0);
      EXPECT_NEAR(p.signedDistance(on_axis), 0, 1e-9);
    }
    // Eq. 2 in the galvo frame: cos(phi) y + sin(phi) z = 0.
    const double phi = m.phi(u);
    const Eigen::Vector3d pg(7, -std::sin(phi) * 300, std::cos(phi) * 300);
    EXPECT_NEAR(p.signedDistance(m.T_cam_galvo * pg), 0, 1e-9);
  }
}

TEST(GalvoModel, MirrorPlanesAreOffsetFromTheAxis) {
  GalvoModel m = simpleModel();
  m.type = GalvoModelType::Mirror;
  m.mirror_offset_mm = 2;
  m.mirror_angle_rad = 45 * kDeg;
  for (double u : {-5.0, 0.5, 4.0}) {
    const double rho = 2 * 2 * std::cos(45 * kDeg - 0.5 * m.phi(u));
    EXPECT_NEAR(m.planeOffset(u), rho, 1e-12);
    const Eigen::Vector3d axis_pt = m.T_cam_galvo.translation();
    EXPECT_NEAR(m.planeAt(u).signedDistance(axis_pt), -rho, 1e-9);
  }
  GalvoModel paper = m;
  paper.type = GalvoModelType::Paper;
  EXPECT_EQ(paper.planeOffset(1), 0);
}

// The mirror model's plane family is exactly the physics of the synthetic galvo (e != 0).
TEST(GalvoModel, MirrorModelReproducesTheReflectionPhysics) {
  SynthGalvo g = SynthGalvo::paperRig(2.0);
  g.jitter_rad = 0;
  GalvoModel m;
  m.type = GalvoModelType::Mirror;
  m.T_cam_galvo = g.T_cam_galvo;  // the truth's frame: y_w is the 0 V normal (45 deg incidence)
  m.u0 = 0;
  m.phi_coeffs = {0, 2 * g.k};
  m.mirror_offset_mm = 2;
  m.mirror_angle_rad = 45 * kDeg;
  for (double u : test::voltages()) {
    const Plane t = g.truePlane(u), p = m.planeAt(u);
    EXPECT_GT(std::abs(t.normal.dot(p.normal)), 1 - 1e-12) << u;
    EXPECT_NEAR(p.signedDistance(g.beamPoint(u)), 0, 1e-9) << u;
  }
}

TEST(GalvoModel, TriangulateIsRayPlaneIntersection) {
  const GalvoModel m = simpleModel();
  const Plane p = m.planeAt(1.0);
  // A point of the plane in front of the camera.
  Eigen::Vector3d x = Eigen::Vector3d(30, -40, 900);
  x -= p.signedDistance(x) * p.normal;
  const auto hit = triangulate(m, x.normalized() * 3.0, 1.0);
  ASSERT_TRUE(hit);
  EXPECT_LT((*hit - x).norm(), 1e-9);
  // Behind the camera and parallel: nothing.
  EXPECT_FALSE(triangulate(m, -x, 1.0));
  const Eigen::Vector3d along = p.normal.cross(Eigen::Vector3d::UnitX()).normalized();
  EXPECT_FALSE(triangulate(m, along - along.dot(p.normal) * p.normal, 1.0).has_value() &&
               std::abs(p.normal.dot(along)) < 1e-15);
  EXPECT_THROW(triangulate(m, Eigen::Vector3d::Zero(), 1.0), std::invalid_argument);
  EXPECT_THROW(triangulate(m, x, NAN), std::invalid_argument);
}

// (d) round trip with a calibrated model: a point on the true plane at U, seen along its camera
// ray (also through a distorted pixel), comes back within 0.05 mm. The 3D error along the ray is
// the model plane's offset there divided by the ray's incidence on the plane (~15 deg of
// triangulation angle here: x4), so with galvo jitter (whose floor is ~0.02 mm of plane offset at
// the ends of the range, see calibrate_galvo_test) the same holds only near the middle.
double roundTrip(const SynthGalvo& g, const GalvoModel& model, double bound) {
  CameraModel cam;
  cam.width = 2448;
  cam.height = 2048;
  cam.fx = cam.fy = 3500;
  cam.cx = 1223.5;
  cam.cy = 1023.5;
  cam.dist.k1 = -0.08;
  cam.dist.k2 = 0.1;
  double worst = 0;
  for (double u : test::voltages(21, -5, 5)) {
    const Plane t = g.truePlane(u), mp = model.planeAt(u);
    const Eigen::Vector3d beam = g.beamPoint(u);
    const Eigen::Vector3d along = t.normal.cross(g.T_cam_galvo.linear().col(0)).normalized();
    for (double s : {-120.0, 0.0, 120.0})
      for (double depth : {-100.0, 0.0, 100.0}) {
        Eigen::Vector3d x = beam + s * g.T_cam_galvo.linear().col(0) + depth * along;
        x -= t.signedDistance(x) * t.normal;  // exactly on the true plane
        const auto hit = triangulate(model, x, u);
        EXPECT_TRUE(hit) << "U = " << u;
        if (!hit) continue;
        const double err = (*hit - x).norm();
        worst = std::max(worst, err);
        EXPECT_NEAR(err, std::abs(mp.signedDistance(x) / mp.normal.dot(x.normalized())), 1e-6);
        EXPECT_LT(err, bound) << "U = " << u;
        const auto hit_px = triangulate(model, cam, cam.project(x), u);
        EXPECT_TRUE(hit_px) << "U = " << u;
        if (hit_px) {
          EXPECT_LT((*hit_px - *hit).norm(), 1e-6);
        }
      }
  }
  return worst;
}

TEST(GalvoModel, TriangulateRoundTripWithCalibratedModel) {
  for (double e : {0.0, 2.0}) {
    SynthGalvo g = SynthGalvo::paperRig(e);
    g.jitter_rad = 0;
    GalvoCalibrationOptions o;
    o.model = e == 0 ? GalvoModelType::Paper : GalvoModelType::Mirror;
    const GalvoCalibration cal = calibrateGalvo(test::observeAll(g, test::voltages(), 21), o);
    const double worst = roundTrip(g, cal.model, 0.05);
    std::printf("[ round trip e = %.0f mm, no jitter ] %s model: worst 3D error %.4f mm\n", e,
                toString(cal.model.type), worst);
  }
}

TEST(GalvoModel, TriangulateRoundTripWithGalvoJitter) {
  for (double e : {0.0, 2.0}) {
    const SynthGalvo g = SynthGalvo::paperRig(e);  // 0.001 deg per command
    GalvoCalibrationOptions o;
    o.model = e == 0 ? GalvoModelType::Paper : GalvoModelType::Mirror;
    const GalvoCalibration cal = calibrateGalvo(test::observeAll(g, test::voltages(), 22), o);
    const double worst = roundTrip(g, cal.model, 0.25);
    std::printf("[ round trip e = %.0f mm, jitter ] %s model: worst 3D error %.4f mm\n", e,
                toString(cal.model.type), worst);
  }
}

TEST(GalvoModel, CheckAndNames) {
  GalvoModel m = simpleModel();
  EXPECT_NO_THROW(m.check());
  m.phi_coeffs = {0};
  EXPECT_THROW(m.check(), std::invalid_argument);
  m = simpleModel();
  m.T_cam_galvo.linear() *= 2;
  EXPECT_THROW(m.check(), std::invalid_argument);
  EXPECT_STREQ(toString(GalvoModelType::Paper), "paper");
  EXPECT_STREQ(toString(GalvoModelType::Mirror), "mirror");
  EXPECT_EQ(galvoModelTypeFromString("mirror"), GalvoModelType::Mirror);
  EXPECT_THROW(galvoModelTypeFromString("lens"), std::invalid_argument);
}

}  // namespace
}  // namespace stria
