# Default drive-wheel tyre of the twin: a pneumatic 14 inch power-wheelchair tyre on a dry,
# clean indoor floor (vinyl, sealed concrete).
name: wheelchair_pneumatic_indoor
source: >
  Chosen for the twin (not a fitted set). Friction levels: rubber on dry indoor floors,
  static 0.8-1.0 and sliding 0.6-0.8 (the Chrono HMMWV set's 0.84/0.75 and Canudas de Wit and
  Tsiotras 1999's 0.9/0.5 bracket them), so mu_s = 0.9, mu_c = 0.7. Stribeck speed 0.1 m/s:
  chair slip speeds stay below about 1 m/s, where the 12.5 m/s of the car-tyre set would make
  h(v) flat and the 0.035 m/s of the HMMWV set would make it a step. Stiffness sigma0 = 300 1/m
  gives a presliding deflection mu_s / sigma0 = 3 mm, the order of the carcass wind-up of a
  pneumatic chair tyre; the lateral carcass is softer (200 1/m). sigma1 = 5 s/m gives a
  bristle damping ratio of about 0.5 for a 30 kg rim-equivalent mass at 400 N load
  (zeta = sigma1 F_n / (2 sqrt(sigma0 F_n m))). sigma2 = 0.005 s/m: rolling and hysteresis
  losses of a soft tyre. Bore radius 0.015 m: two thirds of a 2 cm patch half-length.
lugre:
  sigma0_per_m: 300
  sigma1_s_per_m: 5.0
  sigma2_s_per_m: 0.005
  mu_c: 0.7
  mu_s: 0.9
  v_s_mps: 0.1
  sigma0_lat_per_m: 200
  sigma1_lat_s_per_m: 4.0
  sigma2_lat_s_per_m: 0.005
  bore_radius_m: 0.015
relaxation:
  # relaxation length C_fk / C_fx = 0.04 m, about a quarter of the wheel radius
  carcass_stiffness_N_per_m: 200000
  slip_stiffness_N: 8000
  min_speed_mps: 0.05
