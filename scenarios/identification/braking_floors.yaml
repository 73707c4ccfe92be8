name: ident-braking-floors
description: >
  Identification manoeuvre: three runs at 0.8 m/s, each braked to rest at the runtime's
  1 m/s^2, on a dry floor (theta 1), a wet one (theta 2) and a polished one (theta 3): each
  braking happens inside its floor patch (x = 2.72-3.04, 5.76-6.08, 8.80-9.12 m). Excites
  the tyre's sliding and static friction (mu_c, mu_s) and the Stribeck speed per floor.
duration_s: 15
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: sequence
  limits: {v_max_mps: 1.0, a_long_max_mps2: 1.0}
  steps:
    - speed: {v_mps: 0.8, duration_s: 3}
    - speed: {v_mps: 0.0, duration_s: 0.2}
    - speed: {v_mps: 0.8, duration_s: 3}
    - speed: {v_mps: 0.0, duration_s: 0.2}
    - speed: {v_mps: 0.8, duration_s: 3}
    - speed: {v_mps: 0.0, duration_s: 0.2}
controller:
  type: kanayama
  rate_hz: 200
  state_source: estimated
road:
  contact: lugre
  theta: 1.0
  transition_m: 0.1
  patches:
    - {name: wet, theta: 2.0, rect: {x_min_m: 3.3, x_max_m: 6.3, y_min_m: -2.0, y_max_m: 2.0}}
    - {name: polished, theta: 3.0, rect: {x_min_m: 6.3, x_max_m: 12.0, y_min_m: -2.0, y_max_m: 2.0}}
