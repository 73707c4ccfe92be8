# the chair's kanayama gains (chair/config/chair.yaml)
law: kanayama
gains: {k_x: 1.5, k_y: 2.0, k_th: 3.0, servo_kp: 60.0, servo_ki: 300.0, feedforward: 1.0}
