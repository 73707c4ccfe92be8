name: showcase-split-mu
description: >
  Split-mu straight line at 1 m/s: the right wheel (y < 0) on a wet strip (theta = 3), the
  left on dry floor, LuGre tyre. The yaw disturbance is what a traction controller must reject.
duration_s: 8
initial_pose: {x_m: 0.0, y_m: 0.0, heading_deg: 0}
reference:
  type: constant
  v_mps: 1.0
controller:
  type: kanayama
  rate_hz: 200
  torque_limit_Nm: 60
road:
  contact: lugre
  theta: 1.0
  patches:
    - name: wet strip
      theta: 3.0
      polygon: [[-1.0, -2.0], [20.0, -2.0], [20.0, 0.0], [-1.0, 0.0]]
