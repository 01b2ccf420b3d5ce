// The triple-integrator model of the Kalman filter: state (angle, velocity, acceleration),
// transition over a step dt, process noise for either noise model, and one covariance
// predict-correct step. The covariance depends only on the time steps, R and P0, never on
// the measurements, so one covariance serves every joint.
#pragma once

#include <Eigen/Core>

namespace estbench::kalman {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;

enum class NoiseModel {
    per_step = 0,          // the seed paper: Q = diag(0, 0, q) per nominal step T
    continuous_jerk = 1,   // white jerk of spectral density q_c, integrated over the step
};

// F(dt) = [[1, dt, dt^2/2], [0, 1, dt], [0, 0, 1]].
inline Matrix3 transition(double dt) {
    Matrix3 f;
    f << 1.0, dt, 0.5 * dt * dt,
         0.0, 1.0, dt,
         0.0, 0.0, 1.0;
    return f;
}

struct ProcessNoise {
    NoiseModel model = NoiseModel::per_step;
    double q = 0.01;            // (rad/s^2)^2 per nominal step (per_step)
    double q_c = 0.5;           // (rad/s^3)^2/Hz (continuous_jerk)
    double nominal_period_s = 0.02;

    // Q over an actual step dt. per_step: diag(0, 0, q dt/T); a step of exactly T is the
    // paper's Q, a longer one (a gap) lets the acceleration variance grow in proportion to
    // time, as a random walk does. continuous_jerk: q_c [[dt^5/20, dt^4/8, dt^3/6],
    // [dt^4/8, dt^3/3, dt^2/2], [dt^3/6, dt^2/2, dt]], exact for any dt.
    Matrix3 over(double dt) const {
        Matrix3 noise = Matrix3::Zero();
        if (model == NoiseModel::per_step) {
            noise(2, 2) = q * dt / nominal_period_s;
            return noise;
        }
        const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt, dt5 = dt4 * dt;
        noise << dt5 / 20.0, dt4 / 8.0, dt3 / 6.0,
                 dt4 / 8.0,  dt3 / 3.0, dt2 / 2.0,
                 dt3 / 6.0,  dt2 / 2.0, dt;
        return q_c * noise;
    }
};

// Predicts P over dt and corrects it with a position measurement of variance r, in Joseph
// form (stays symmetric positive definite over millions of steps). Returns the gain K.
inline Vector3 predict_and_correct(Matrix3& covariance, const Matrix3& f, const Matrix3& q,
                                   double r) {
    const Matrix3 prior = f * covariance * f.transpose() + q;
    const double innovation_variance = prior(0, 0) + r;
    const Vector3 gain = prior.col(0) / innovation_variance;
    Matrix3 i_minus_kh = Matrix3::Identity();
    i_minus_kh.col(0) -= gain;
    const Matrix3 posterior =
        i_minus_kh * prior * i_minus_kh.transpose() + (r * gain) * gain.transpose();
    covariance = 0.5 * (posterior + posterior.transpose());
    return gain;
}

}  // namespace estbench::kalman
