name: showcase-turn-on-spot
description: >
  Turning on the spot at 0.8 rad/s: the patch spin (bore) moment of the LuGre tyre resists it,
  as a real tyre does.
duration_s: 8
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: constant
  v_mps: 0.0
  w_radps: 0.8
controller:
  type: kanayama
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
