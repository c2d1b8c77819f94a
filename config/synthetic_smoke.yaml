# Synthetic measured data for the smoke-scale proof of the loop (tests/workflow/test_loop.sh):
# merged over config/smoke.yaml. Two hidden effects and a case with none, at a known mu_s, mu_r
# inside the design; case names say nothing of what made them. Strengths: one seed of each at
# (0.3, 0.05) moved the fill heights by 5-15 sd of their noise (box +4.6 mm and cylinder +7.4 mm
# for aspect_scale 0.3; box -8 mm, cylinder base radius +4.8 mm for size_std 0.25), while
# cohesion 40000 J/m^3 moved nothing beyond noise and 200000 stopped the box from flowing.
# Noise: an angle read by protractor scatters ~1 deg (Table 2); a fill or heap height read off a
# ruler ~0.5 mm; a base radius ~1 mm; a discharged mass fraction ~0.01.
synthetic:
  cases:
    - {name: tiny_synthetic_a, effect: aspect_scale, theta: 0.3, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
    - {name: tiny_synthetic_b, effect: size_std, theta: 0.25, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
    - {name: tiny_synthetic_c, effect: none, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
  observables:
    acrylic_box: [angle, fill_height, heap_height, discharged_fraction]
    aluminium_cylinder: [angle, fill_height, heap_height, heap_base_radius]
  noise: {angle: 1.0, fill_height: 0.0005, heap_height: 0.0005, heap_base_radius: 0.001, discharged_fraction: 0.01}
