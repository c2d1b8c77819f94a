# Synthetic measured data for the smoke-scale proof of the loop (tests/workflow/test_loop.sh):
# merged over config/smoke.yaml. Two hidden effects and a case with none, at a known mu_s, mu_r
# inside the design. Noise: an angle read by protractor scatters ~1 deg (Table 2); a fill or heap
# height read off a ruler ~0.5 mm; a base radius ~1 mm; a discharged mass fraction ~0.01.
synthetic:
  cases:
    - {name: tiny_hidden_cohesion, effect: cohesion, theta: 40000.0, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
    - {name: tiny_hidden_wall_friction, effect: wall_static_friction, theta: 1.0, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
    - {name: tiny_no_effect, effect: none, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
  observables:
    acrylic_box: [angle, fill_height, heap_height, discharged_fraction]
    aluminium_cylinder: [angle, fill_height, heap_height, heap_base_radius]
  noise: {angle: 1.0, fill_height: 0.0005, heap_height: 0.0005, heap_base_radius: 0.001, discharged_fraction: 0.01}
