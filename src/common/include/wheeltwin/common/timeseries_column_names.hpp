// The names of the columns of timeseries.csv (the unit in the suffix): the one place they are
// spelled. The run layer's writer pairs each with its value (run/timeseries_columns.hpp, which
// also fixes their order); the renderer, the figures and the CLI find the columns by these names.
#pragma once

namespace wheeltwin::common::column {

// time and reference: C_r's pose and the reference speeds
inline constexpr char t_s[] = "t_s";
inline constexpr char ref_x_m[] = "ref_x_m";
inline constexpr char ref_y_m[] = "ref_y_m";
inline constexpr char ref_th_rad[] = "ref_th_rad";
inline constexpr char ref_v_mps[] = "ref_v_mps";
inline constexpr char ref_w_radps[] = "ref_w_radps";
// the chair: C's pose and the body speeds
inline constexpr char x_m[] = "x_m";
inline constexpr char y_m[] = "y_m";
inline constexpr char th_rad[] = "th_rad";
inline constexpr char v_mps[] = "v_mps";
inline constexpr char w_radps[] = "w_radps";
// the controller's tracking error of P (body frame) and C's position error
inline constexpr char e_x_m[] = "e_x_m";
inline constexpr char e_y_m[] = "e_y_m";
inline constexpr char e_th_rad[] = "e_th_rad";
inline constexpr char pos_err_m[] = "pos_err_m";
// drive wheels: spin rates, torques, normal loads, slip speeds, road condition, bristles
inline constexpr char wheel_speed_r_radps[] = "wheel_speed_r_radps";
inline constexpr char wheel_speed_l_radps[] = "wheel_speed_l_radps";
inline constexpr char tau_r_Nm[] = "tau_r_Nm";
inline constexpr char tau_l_Nm[] = "tau_l_Nm";
inline constexpr char fn_r_N[] = "fn_r_N";
inline constexpr char fn_l_N[] = "fn_l_N";
inline constexpr char slip_r_mps[] = "slip_r_mps";
inline constexpr char slip_l_mps[] = "slip_l_mps";
inline constexpr char theta_r[] = "theta_r";
inline constexpr char theta_l[] = "theta_l";
inline constexpr char z_r_m[] = "z_r_m";
inline constexpr char z_l_m[] = "z_l_m";
// P's position
inline constexpr char px_m[] = "px_m";
inline constexpr char py_m[] = "py_m";
// the load solve: drive wheels, casters, anti-tip wheels
inline constexpr char fn_solve_r_N[] = "fn_solve_r_N";
inline constexpr char fn_solve_l_N[] = "fn_solve_l_N";
inline constexpr char fn_caster_r_N[] = "fn_caster_r_N";
inline constexpr char fn_caster_l_N[] = "fn_caster_l_N";
inline constexpr char fn_antitip_r_N[] = "fn_antitip_r_N";
inline constexpr char fn_antitip_l_N[] = "fn_antitip_l_N";
// the control step's status code
inline constexpr char ctrl_status[] = "ctrl_status";
// with the traction stage: the reference's delay and whether the path-rate governor acts
inline constexpr char reference_delay_s[] = "reference_delay_s";
inline constexpr char governor_active[] = "governor_active";
// with the traction stage: the law's torque, the stage's output and its per-wheel caps
inline constexpr char law_tau_r_Nm[] = "law_tau_r_Nm";
inline constexpr char law_tau_l_Nm[] = "law_tau_l_Nm";
inline constexpr char stage_tau_r_Nm[] = "stage_tau_r_Nm";
inline constexpr char stage_tau_l_Nm[] = "stage_tau_l_Nm";
inline constexpr char cap_r_Nm[] = "cap_r_Nm";
inline constexpr char cap_l_Nm[] = "cap_l_Nm";

}  // namespace wheeltwin::common::column
