// A fixed-size discrete Kalman filter core: prediction with a given transition and process
// noise, and a batch measurement update in Joseph form with an optional per-state gain mask
// (a Schmidt "consider" update for states that must not move). The EKF of the slip model
// (slip_ekf.hpp) linearises around its estimate and calls this core; a linear model calls it
// directly. Header-only, allocation-free, never throws.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace wheeltwin::control {

/// Kalman filter over N states with measurement vectors of size M.
template <int N, int M>
class KalmanFilter {
 public:
  using StateVector = Eigen::Matrix<double, N, 1>;
  using StateMatrix = Eigen::Matrix<double, N, N>;
  using MeasVector = Eigen::Matrix<double, M, 1>;
  using MeasMatrix = Eigen::Matrix<double, M, M>;
  using MeasJacobian = Eigen::Matrix<double, M, N>;
  using GainMatrix = Eigen::Matrix<double, N, M>;

  /// Sets the estimate x0 and its covariance P0 (symmetric, positive definite).
  void reset(const StateVector& x0, const StateMatrix& P0) noexcept {
    x_ = x0;
    P_ = P0;
    nis_ = 0.0;
  }

  /// Prediction: x <- x_pred (the caller's propagated state: Phi x for a linear model) and
  /// P <- Phi P Phi' + Qd.
  void predict(const StateVector& x_pred, const StateMatrix& Phi, const StateMatrix& Qd) noexcept {
    x_ = x_pred;
    P_ = Phi * P_ * Phi.transpose() + Qd;
    symmetrise();
  }

  /// Measurement update with innovation nu = y - h(x), Jacobian H and noise covariance R.
  /// Rows of the gain where gain_mask is 0 are zeroed: those states keep their value, and the
  /// Joseph form keeps their covariance consistent with the suboptimal gain. Returns false
  /// (and changes nothing) when the innovation covariance is not positive definite.
  bool update(const MeasVector& nu, const MeasJacobian& H, const MeasMatrix& R,
              const StateVector& gain_mask = StateVector::Ones()) noexcept {
    const GainMatrix PHt = P_ * H.transpose();
    const MeasMatrix S = H * PHt + R;
    const Eigen::LLT<MeasMatrix> llt(S);
    if (llt.info() != Eigen::Success) return false;
    GainMatrix K = llt.solve(PHt.transpose()).transpose();
    K = gain_mask.asDiagonal() * K;
    x_ += K * nu;
    const StateMatrix IKH = StateMatrix::Identity() - K * H;
    P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
    symmetrise();
    nis_ = nu.dot(llt.solve(nu));
    return true;
  }

  StateVector& x() noexcept { return x_; }
  const StateVector& x() const noexcept { return x_; }
  StateMatrix& P() noexcept { return P_; }
  const StateMatrix& P() const noexcept { return P_; }
  /// Normalised innovation squared nu' S^-1 nu of the last update [-].
  double nis() const noexcept { return nis_; }

 private:
  void symmetrise() noexcept { P_ = 0.5 * (P_ + P_.transpose()).eval(); }

  StateVector x_ = StateVector::Zero();
  StateMatrix P_ = StateMatrix::Identity();
  double nis_ = 0.0;
};

/// Matrix exponential e^A of a fixed-size square matrix by scaling and squaring with a
/// 12th-order Taylor polynomial (the scaled matrix has 1-norm <= 0.5, so the truncation error
/// is below 1e-15 relative). Allocation-free.
template <int N>
Eigen::Matrix<double, N, N> matrix_exponential(const Eigen::Matrix<double, N, N>& A) noexcept {
  using Mat = Eigen::Matrix<double, N, N>;
  const double norm = A.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  double scale = 1.0;
  while (norm * scale > 0.5 && squarings < 60) {
    scale *= 0.5;
    ++squarings;
  }
  // Paterson-Stockmeyer: sum_k X^k / k! = B0 + X^4 (B1 + X^4 (B2 + X^4 / 12!)), with
  // B_j = sum_{i<4} X^i / (4j + i)!: five products instead of twelve
  const Mat X1 = A * scale;
  const Mat X2 = X1 * X1;
  const Mat X3 = X2 * X1;
  const Mat X4 = X2 * X2;
  double c[13];
  c[0] = 1.0;
  for (int k = 1; k <= 12; ++k) c[k] = c[k - 1] / static_cast<double>(k);
  auto block = [&](int j) -> Mat {
    return c[4 * j] * Mat::Identity() + c[4 * j + 1] * X1 + c[4 * j + 2] * X2 + c[4 * j + 3] * X3;
  };
  Mat E = block(2) + c[12] * X4;
  E = block(1) + X4 * E;
  E = block(0) + X4 * E;
  for (int i = 0; i < squarings; ++i) E = (E * E).eval();
  return E;
}

}  // namespace wheeltwin::control
