# Tuning the slip backstepping controller (law 4.4) on T5.1-like cases against LuGre
# contact: `wheeltwin tune scenarios/tuning/slip_backstepping_t51.yaml --out DIR` (about
# 2.5 min on 2 cores). The runs use the chair's 60 N m motors and the law's LuGre gains matched
# to the twin's tyre, as scenarios/lugre/T5.1_backstepping_slip_theta2.yaml does.
name: slip_backstepping_t51
scenarios: [sets/t51_tuning_set.yaml]
held_out: [sets/t51_held_out.yaml]
gains:
  k_x: {min: 0.2, max: 20}
  k_y: {min: 0.2, max: 40}
  k_th: {min: 0.2, max: 20}
  k1: {min: 0.5, max: 60}
  k2: {min: 0.5, max: 60}
  k_wheel: {min: 2, max: 200}
  slip_limit_mps: {min: 0.01, max: 1}
objective:
  position_rms: 1.0     # per metre of RMS |C - C_r|
  heading_rms: 0.2      # per radian of RMS heading error
  energy: 0.0
  chattering: 0.002     # per torque sign change per second
  saturation: 0.05      # per second at the torque limit
  divergence: 10.0      # per diverged run
algorithm: crs2        # global: SBPLX from the defaults stalls in a local minimum
budget: 160
seed: 1
