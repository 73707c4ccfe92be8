name: chrono_hmmwv
source: >
  Project Chrono, HMMWV LuGre tyre (ChLugreTire, removed in 2022): longitudinal/lateral
  sigma0 = 181/60 1/m, sigma1 = 1/0.1 s/m, sigma2 = 0.02/0.002 s/m, mu_c = 0.75,
  mu_s = 0.84, v_s = 0.035 m/s. Chrono integrated the two directions independently; here they
  share one friction budget.
lugre:
  sigma0_per_m: 181
  sigma1_s_per_m: 1.0
  sigma2_s_per_m: 0.02
  mu_c: 0.75
  mu_s: 0.84
  v_s_mps: 0.035
  sigma0_lat_per_m: 60
  sigma1_lat_s_per_m: 0.1
  sigma2_lat_s_per_m: 0.002
  bore_radius_m: 0.015
