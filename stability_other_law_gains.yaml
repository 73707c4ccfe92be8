law: backstepping_slip
gains: {k_x: 2}
