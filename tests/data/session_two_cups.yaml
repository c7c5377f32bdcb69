# The mission session test desk (issue 16): two cups of clearly different volumes out of
# order (the larger on the left as seen from the arm), for sort-cups with two goals.
# Paths are relative to this file. Format: docs/formats.md.
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: ../../assets/textures/cc0/wood_013_color_512.jpg
  texture_tile: 0.3         # m per texture repeat

lights:
  ambient: 0.35
  directional:
    - {direction: [0.3, 0.2, -1.0], colour: [1.0, 1.0, 0.97], intensity: 0.55}
    - {direction: [-0.4, -0.3, -0.6], colour: [0.9, 0.95, 1.0], intensity: 0.25}

camera:                     # Kinect-like RGB-D camera on the wrist
  width: 640
  height: 480
  fx: 525.0
  fy: 525.0
  cx: 319.5
  cy: 239.5
  near: 0.05
  far: 4.0

sensor_noise:
  enabled: true
  depth_sigma: [0.0012, 0.0019, 0.4]   # sigma(z) = a + b (z - z0)^2, m
  disparity_step_px: 0.125
  baseline: 0.075
  min_range: 0.15
  max_range: 3.5
  rgb_sigma: 2.0
  seed: 1

arm:
  urdf: ../../assets/robot/kinova_mico/urdf/m1n6s200_standalone.urdf
  base_pose: [0, 0, 0, 0, 0, 0]        # x y z (m) roll pitch yaw (deg)
  encoder_noise_deg: 0.03
  seed: 3

detector:
  enabled: true
  jitter_px: [2, 5]
  miss_rate: 0.05
  confusion_rate: 0.02
  score: [0.85, 0.07]
  min_pixels: 60
  seed: 7

objects:
  - {name: cup_mid, class: cup, shape: cylinder, position: [0.46, 0.22], size: [0.075, 0.075, 0.090],
     texture: ../../assets/textures/public_domain/Klimt_558x560.png, mass: 0.18}
  - {name: cup_small, class: cup, shape: cylinder, position: [0.46, 0.02], size: [0.060, 0.060, 0.070],
     texture: ../../assets/textures/public_domain/starry_night.jpg, mass: 0.12}
