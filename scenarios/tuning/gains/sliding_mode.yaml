# sliding_mode with its LuGre gains matched to the twin's tyre (as scenarios/lugre/T5.1, T6.1)
law: sliding_mode
gains: {sigma0: 300, sigma1: 5, sigma2: 0.005, mu_c: 0.7, mu_s: 0.9, v_s: 0.1}
