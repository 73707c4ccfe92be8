<!--
  wheeltwin: rear-wheel-drive power wheelchair with a seated 75 kg occupant (MuJoCo 2.2.2 MJCF).

  Class of chair: rear-wheel-drive 24 V power chair of the Invacare type used in
  the dissertation (two 12 V deep-cycle batteries, two passive swivel casters in front, 14x3
  pneumatic drive tyres, 8 inch casters). Every number below is listed with its unit and source
  in models/README.md; the derived quantities m, m_w, m_c, I, I_w, R, r, d there are computed
  from this compiled model by tests/model (test_model prints them).

  Frames: the body `chassis` has its origin at the drive-axle midpoint P at wheel-centre height,
  x forward, y left, z up. All child bodies except the wheels and casters are welded to it, so
  each keeps its own mass. Every body has an explicit <inertial>, so visual geoms (and the
  meshes a later issue adds) never change masses or inertias. The inertials of the welded
  bodies are those of their visual primitives as uniform solids carrying the part masses
  listed in the comment above each body (computed once by MuJoCo from geoms with `mass`).

  Collisions: only the four wheel spheres touch the floor (wheel contype=2 conaffinity=1,
  floor contype=1 conaffinity=2; every other geom contype=0 conaffinity=0).
-->
<mujoco model="wheelchair">
  <compiler autolimits="true" angle="radian"/>
  <!-- elliptic friction cones with impratio 10: MuJoCo's soft friction creeps less (native-contact baseline) -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81" cone="elliptic" impratio="10"/>
  <visual>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <default>
    <!-- body geoms are visual only and never collide -->
    <geom contype="0" conaffinity="0" group="1" rgba="0.25 0.27 0.30 1"/>
    <default class="wheel_collision">
      <geom type="sphere" contype="2" conaffinity="1" group="3" condim="3"
            friction="1 0.005 0.0001" rgba="0.9 0.2 0.2 0.3"/>
    </default>
    <default class="tyre_visual">
      <geom type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.08 0.08 0.08 1"/>
    </default>
    <default class="occupant">
      <geom rgba="0.55 0.45 0.38 1"/>
    </default>
    <default class="seat">
      <geom rgba="0.12 0.16 0.28 1"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1="0.62 0.62 0.60" rgb2="0.52 0.52 0.50"/>
    <material name="floor" texture="grid" texrepeat="30 30" reflectance="0"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0 -1" directional="true" diffuse="0.8 0.8 0.8"/>
    <!-- the ground: a plane, so a contact model can recognise it -->
    <geom name="floor" type="plane" size="30 30 0.1" material="floor" group="0"
          contype="1" conaffinity="2" condim="3" friction="1 0.005 0.0001"/>

    <!-- chassis origin = axle midpoint P at wheel-centre height (r = 0.17 m above the floor) -->
    <body name="chassis" pos="0 0 0.17">
      <freejoint name="root"/>
      <inertial pos="-0.05 0 0.12" mass="4" fullinertia="0.0107 0.0155 0.0219 0 0 0"/>
      <camera name="track" mode="trackcom" pos="-2.6 -1.6 1.5" xyaxes="0.52 -0.85 0 0.3 0.18 0.94"/>
      <!-- chassis 4 kg: controller, power module and wiring under the seat -->
      <geom name="electronics" type="box" size="0.10 0.08 0.04" pos="-0.05 0 0.12"/>
      <site name="imu" pos="0.10 0 0.10" size="0.015" rgba="0 0.8 0.2 1" group="2"/>
      <!-- ultrasound rangefinders on the footrest hangers, +z forward, right to left, splayed -->
      <site name="us_0" pos="0.60 -0.20 0.18" zaxis="0.866 -0.5 0" size="0.012" rgba="0.9 0.6 0 1" group="2"/>
      <site name="us_1" pos="0.60 -0.07 0.18" zaxis="0.985 -0.174 0" size="0.012" rgba="0.9 0.6 0 1" group="2"/>
      <site name="us_2" pos="0.60 0.07 0.18" zaxis="0.985 0.174 0" size="0.012" rgba="0.9 0.6 0 1" group="2"/>
      <site name="us_3" pos="0.60 0.20 0.18" zaxis="0.866 0.5 0" size="0.012" rgba="0.9 0.6 0 1" group="2"/>

      <!-- frame 38 kg: rails 5 + 5, tray 6, seat column 4, gearboxes 3.5 + 3.5, motors 4 + 4,
           caster head tubes 1 + 1, anti-tipper 1 -->
      <body name="frame">
        <inertial pos="0.1382 0 -0.0034" mass="38" fullinertia="1.1878 1.3585 2.2008 0 -0.0083 0"/>
        <geom name="rail_right" type="box" size="0.32 0.02 0.025" pos="0.20 -0.20 -0.03"/>
        <geom name="rail_left" type="box" size="0.32 0.02 0.025" pos="0.20 0.20 -0.03"/>
        <geom name="battery_tray" type="box" size="0.20 0.18 0.01" pos="0.20 0 -0.08"/>
        <geom name="seat_column" type="cylinder" size="0.03 0.12" pos="0.10 0 0.14"/>
        <geom name="gearbox_right" type="box" size="0.06 0.03 0.06" pos="0 -0.19 0"/>
        <geom name="gearbox_left" type="box" size="0.06 0.03 0.06" pos="0 0.19 0"/>
        <geom name="motor_housing_right" type="cylinder" size="0.045 0.09" pos="0.12 -0.15 0" zaxis="1 0 0"/>
        <geom name="motor_housing_left" type="cylinder" size="0.045 0.09" pos="0.12 0.15 0" zaxis="1 0 0"/>
        <geom name="head_tube_right" type="cylinder" size="0.025 0.04" pos="0.52 -0.22 0.07"/>
        <geom name="head_tube_left" type="cylinder" size="0.025 0.04" pos="0.52 0.22 0.07"/>
        <geom name="anti_tipper" type="capsule" size="0.015" fromto="-0.35 -0.18 -0.05 -0.35 0.18 -0.05"/>
      </body>

      <!-- battery pack 48 kg: two 12 V BCI group-24 AGM batteries, 260 x 173 x 225 mm, 24 + 24 -->
      <body name="battery_pack">
        <inertial pos="0.22 0 0.0425" mass="48" fullinertia="0.6939 0.4729 0.7618 0 0 0"/>
        <geom name="battery_right" type="box" size="0.13 0.0865 0.1125" pos="0.22 -0.088 0.0425"
              rgba="0.15 0.15 0.15 1"/>
        <geom name="battery_left" type="box" size="0.13 0.0865 0.1125" pos="0.22 0.088 0.0425"
              rgba="0.15 0.15 0.15 1"/>
      </body>

      <!-- seat 22 kg (surface 0.50 m above the floor): pan 8, backrest 6, armrests 1.5 + 1.5,
           footrest hangers 1.5 + 1.5, footplates 1 + 1 -->
      <body name="seat" childclass="seat">
        <inertial pos="0.125 0 0.3527" mass="22" fullinertia="1.7768 2.3413 1.6142 0 0.954 0"/>
        <geom name="seat_pan" type="box" size="0.22 0.23 0.04" pos="0.12 0 0.29"/>
        <geom name="backrest" type="box" size="0.04 0.22 0.27" pos="-0.12 0 0.60"/>
        <geom name="armrest_right" type="box" size="0.15 0.03 0.02" pos="0.08 -0.26 0.56"/>
        <geom name="armrest_left" type="box" size="0.15 0.03 0.02" pos="0.08 0.26 0.56"/>
        <geom name="hanger_right" type="capsule" size="0.015" fromto="0.32 -0.14 0.25 0.50 -0.14 -0.05"/>
        <geom name="hanger_left" type="capsule" size="0.015" fromto="0.32 0.14 0.25 0.50 0.14 -0.05"/>
        <geom name="footplate_right" type="box" size="0.07 0.08 0.008" pos="0.52 -0.10 -0.07"/>
        <geom name="footplate_left" type="box" size="0.07 0.08 0.008" pos="0.52 0.10 -0.07"/>
      </body>

      <!-- occupant 75 kg (ISO 7176-11 dummy class, Winter's segment fractions): trunk 37.275,
           head 6.075, arms 3.75 + 3.75, thighs 7.5 + 7.5, shanks with feet 4.575 + 4.575 -->
      <body name="occupant" childclass="occupant">
        <inertial pos="0.1541 0 0.5773" mass="75" fullinertia="6.0445 7.3694 2.944 0 2.2077 0"/>
        <geom name="trunk" type="capsule" size="0.13" fromto="0.06 0 0.42 0.04 0 0.86"/>
        <geom name="head" type="sphere" size="0.10" pos="0.05 0 1.08"/>
        <geom name="arm_right" type="capsule" size="0.045" fromto="0.04 -0.21 0.82 0.22 -0.24 0.60"/>
        <geom name="arm_left" type="capsule" size="0.045" fromto="0.04 0.21 0.82 0.22 0.24 0.60"/>
        <geom name="thigh_right" type="capsule" size="0.07" fromto="0.08 -0.10 0.40 0.45 -0.10 0.40"/>
        <geom name="thigh_left" type="capsule" size="0.07" fromto="0.08 0.10 0.40 0.45 0.10 0.40"/>
        <geom name="shank_right" type="capsule" size="0.05" fromto="0.47 -0.10 0.36 0.50 -0.10 -0.02"/>
        <geom name="shank_left" type="capsule" size="0.05" fromto="0.47 0.10 0.36 0.50 0.10 -0.02"/>
      </body>

      <!-- drive wheels: 14x3 pneumatic, r = 0.17 m; +angle rolls forward (axis +y for both);
           armature = motor rotor 1.2e-4 kg m^2 x gear ratio 32^2 -->
      <body name="wheel_right" pos="0 -0.27 0">
        <joint name="wheel_right_joint" type="hinge" axis="0 1 0" armature="0.1229" damping="0.02"/>
        <inertial pos="0 0 0" mass="3.0" diaginertia="0.021 0.038 0.021"/>
        <geom name="wheel_right_collision" class="wheel_collision" size="0.17"/>
        <geom name="wheel_right_visual" class="tyre_visual" size="0.17" fromto="0 -0.038 0 0 0.038 0"/>
      </body>
      <body name="wheel_left" pos="0 0.27 0">
        <joint name="wheel_left_joint" type="hinge" axis="0 1 0" armature="0.1229" damping="0.02"/>
        <inertial pos="0 0 0" mass="3.0" diaginertia="0.021 0.038 0.021"/>
        <geom name="wheel_left_collision" class="wheel_collision" size="0.17"/>
        <geom name="wheel_left_visual" class="tyre_visual" size="0.17" fromto="0 -0.038 0 0 0.038 0"/>
      </body>

      <!-- swivel casters: vertical swivel 0.52 m ahead of P, 0.05 m trail, 8 inch wheel -->
      <body name="caster_right_fork" pos="0.52 -0.22 0.05">
        <joint name="caster_right_swivel" type="hinge" axis="0 0 1" damping="0.02"/>
        <inertial pos="-0.025 0 -0.06" mass="0.8" diaginertia="0.0012 0.0012 0.0006"/>
        <geom name="caster_right_fork_visual" type="box" size="0.035 0.035 0.06" pos="-0.025 0 -0.06"/>
        <body name="caster_right_wheel" pos="-0.05 0 -0.12">
          <joint name="caster_right_spin" type="hinge" axis="0 1 0" damping="0.002"/>
          <inertial pos="0 0 0" mass="1.0" diaginertia="0.0028 0.005 0.0028"/>
          <geom name="caster_right_collision" class="wheel_collision" size="0.10"/>
          <geom name="caster_right_visual" class="tyre_visual" size="0.10" fromto="0 -0.025 0 0 0.025 0"/>
        </body>
      </body>
      <body name="caster_left_fork" pos="0.52 0.22 0.05">
        <joint name="caster_left_swivel" type="hinge" axis="0 0 1" damping="0.02"/>
        <inertial pos="-0.025 0 -0.06" mass="0.8" diaginertia="0.0012 0.0012 0.0006"/>
        <geom name="caster_left_fork_visual" type="box" size="0.035 0.035 0.06" pos="-0.025 0 -0.06"/>
        <body name="caster_left_wheel" pos="-0.05 0 -0.12">
          <joint name="caster_left_spin" type="hinge" axis="0 1 0" damping="0.002"/>
          <inertial pos="0 0 0" mass="1.0" diaginertia="0.0028 0.005 0.0028"/>
          <geom name="caster_left_collision" class="wheel_collision" size="0.10"/>
          <geom name="caster_left_visual" class="tyre_visual" size="0.10" fromto="0 -0.025 0 0 0.025 0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- wheel torque in N m (gear 1); limit = peak motor torque 2.7 N m x ratio 32 x efficiency
       0.7, just below the 62 N m at which the occupied chair tips backwards from rest -->
  <actuator>
    <motor name="motor_right" joint="wheel_right_joint" gear="1" ctrlrange="-60 60"/>
    <motor name="motor_left" joint="wheel_left_joint" gear="1" ctrlrange="-60 60"/>
  </actuator>

  <sensor>
    <jointpos name="enc_right_pos" joint="wheel_right_joint"/>
    <jointpos name="enc_left_pos" joint="wheel_left_joint"/>
    <jointvel name="enc_right_vel" joint="wheel_right_joint"/>
    <jointvel name="enc_left_vel" joint="wheel_left_joint"/>
    <accelerometer name="imu_accel" site="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <rangefinder name="range_0" site="us_0"/>
    <rangefinder name="range_1" site="us_1"/>
    <rangefinder name="range_2" site="us_2"/>
    <rangefinder name="range_3" site="us_3"/>
  </sensor>
</mujoco>
