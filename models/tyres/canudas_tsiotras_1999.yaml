name: canudas_tsiotras_1999
source: >
  C. Canudas de Wit and P. Tsiotras, "Dynamic tire friction models for vehicle traction
  control", Proc. 38th IEEE CDC, 1999, lumped LuGre parameters (car tyre, dry asphalt);
  the set used in the dissertation's chapter 3. Isotropic lateral terms (the paper is 1-D).
lugre:
  sigma0_per_m: 40
  sigma1_s_per_m: 4.9487
  sigma2_s_per_m: 0.0018
  mu_c: 0.5
  mu_s: 0.9
  v_s_mps: 12.5
  bore_radius_m: 0.015
