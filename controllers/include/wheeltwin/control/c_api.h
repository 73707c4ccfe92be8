/* C ABI of the wheeltwin controller library: create / reset / step / destroy over plain
 * structs, so that any runtime or language can link the same build. Wheel pairs are
 * [right, left]; all quantities SI. No function allocates after wt_controller_create(),
 * and none throws. */
#ifndef WHEELTWIN_CONTROL_C_API_H_
#define WHEELTWIN_CONTROL_C_API_H_

#ifdef __cplusplus
extern "C" {
#endif

/* Version of this ABI: raised whenever a struct below or a function's meaning changes. */
#define WT_ABI_VERSION 1

/* Platform parameters, the dissertation's symbols (see types.hpp for meanings); h_cg_m and
 * wheelbase_m (0: unknown) are needed by the EKF's load transfer. */
typedef struct wt_platform {
  double m_kg, m_w_kg, I_kgm2, I_w_kgm2, R_m, r_m, d_m, g_mps2;
  double h_cg_m, wheelbase_m;
} wt_platform;

/* Controller configuration. gain_names/gain_values hold n_gains entries; names are copied. */
typedef struct wt_config {
  wt_platform platform;
  double rate_hz;
  double torque_limit_Nm;
  double torque_rate_limit_Nmps;
  double max_input_age_s;
  int use_oracle;  /* 0: encoder + AHRS estimate, 1: oracle states */
  const char* law; /* e.g. "kanayama" */
  int n_gains;
  const char* const* gain_names;
  const double* gain_values;
  int estimator;    /* 0: the dissertation's chain, 1: the slip-model EKF (default settings) */
  int traction_off; /* 0: the traction stage with its defaults (docs/traction.md), 1: no stage */
} wt_config;

typedef struct wt_measurements {
  double t_s;
  double wheel_angle_rad[2];
  double wheel_speed_radps[2];
  double accel_body_mps2[3];
  double gyro_body_radps[3];
  double rpy_rad[3];
  double range_m[4];
} wt_measurements;

typedef struct wt_oracle {
  double pose_P[3];
  double eta[2];
  double bristle_m[2];
  double normal_load_N[2];
  double theta[2];
} wt_oracle;

typedef struct wt_reference {
  double pose[3];
  double eta[2];
  double eta_dot[2];
  double eta_ddot[2];
} wt_reference;

typedef struct wt_command {
  double torque_Nm[2];
  int status; /* wheeltwin::control::Status; negative means zero torque */
} wt_command;

/* The EKF's estimate and variances (the fields of SlipEkfEstimate, slip_ekf.hpp). */
typedef struct wt_estimate {
  double v_mps, w_radps;
  double slip_speed_mps[2];
  double bristle_m[2];
  double normal_load_N[2];
  double theta;
  double gyro_bias_radps;
  double accel_bias_mps2[2];
  double v_var, w_var;
  double slip_speed_var[2];
  double bristle_var[2];
  double normal_load_var[2];
  double theta_var;
  double friction_use;
  int theta_updated;
} wt_estimate;

typedef struct wt_controller wt_controller;

/* Creates a controller; returns NULL and writes a negative status to *status on failure. */
wt_controller* wt_controller_create(const wt_config* config, int* status);
/* Resets the estimator to start pose (x, y, th of the axle midpoint) at time t_s. */
int wt_controller_reset(wt_controller* c, const double start_pose_P[3], double t_s);
/* One control period; oracle may be NULL unless use_oracle is set. */
wt_command wt_controller_step(wt_controller* c, const wt_measurements* meas,
                              const wt_oracle* oracle, const wt_reference* ref);
/* WT_ABI_VERSION of the library as it was built (compare with the header's). */
int wt_abi_version(void);

/* Copies the EKF's last estimate to *out; kInvalidParameter (-4) unless the controller was
 * created with estimator 1. */
int wt_controller_estimate(const wt_controller* c, wt_estimate* out);
/* Short name of a status code. */
const char* wt_status_string(int status);
void wt_controller_destroy(wt_controller* c);

#ifdef __cplusplus
}
#endif

#endif /* WHEELTWIN_CONTROL_C_API_H_ */
