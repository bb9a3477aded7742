# S-175 ITTC container ship at its design loading, as in the VERES run of
# cybergalactic/MSS (HYDRO/vessels_shipx/s175); see README.md for every number's source.
name: s175
hull:
  offsets: s175.offsets
  origin_x: 87.5               # body origin at Lpp/2 (the file's x runs from the aft perpendicular)
loading:
  datum: baseline              # draft and KG above the baseline (the keel is at height 0 of the table)
  draft: 9.5                   # even keel
  kg: 9.55
  lcg: -2.55                   # m forward of Lpp/2 (2.55 m aft)
  # mass: the displaced mass (24609.62 t in VERES, which enforces the mass balance; 24615 t here)
  gyration: {roll: 8.331, pitch: 42.0, yaw: 42.0}
environment: {rho: 1025, g: 9.81}
analysis:
  method: closefit
  strips: 40
  # VERES's 36 wave frequencies, 2 pi / T for T = 60, 30, 25, 20, 19, ..., 2.5, 2 s
  omega: [0.1047198, 0.2094395, 0.2513274, 0.3141593, 0.330694, 0.3490659, 0.3695991, 0.3926991, 0.4053668,
          0.418879, 0.4333231, 0.448799, 0.4654211, 0.483322, 0.5026549, 0.5235988, 0.5463639, 0.5711987,
          0.5983986, 0.6283185, 0.6613879, 0.6981317, 0.7391983, 0.7853982, 0.8377581, 0.8975979, 0.9666439,
          1.047198, 1.142397, 1.256637, 1.396263, 1.570796, 1.795196, 2.094395, 2.513274, 3.141593]
  headings_deg: [180, 150, 120, 90, 60, 30, 0]   # VERES 0, 30, ..., 180 (its 0 = head seas)
  speeds: [0.0, 2.572222, 5.144444, 7.716667, 10.288889]   # 0, 5, 10, 15, 20 kn (Fn 0 to 0.248)
  roll_damping:
    critical_fraction: 0.0
    viscous: ikeda
    wave_amplitude: 1.0
appendages:
  bilge_keels:                 # VERES: 0.35 m on its sections 10-16 from the stern (x = 61.25 to 113.75 m from the AP)
    - {length: 52.5, height: 0.35, x: 0.0}
points:
  - {name: bridge, x: 70.0, y: 0.0, z: 25.0}
  - {name: bow, x: 85.0, y: 0.0, z: 1.5}
