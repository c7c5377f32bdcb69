# Paper scene 5: objects of very different sizes (2.5 cm to 25 cm).
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md.
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/cc0/wood_013_color_512.jpg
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
  urdf: robot/kinova_mico/urdf/m1n6s200_standalone.urdf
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
  - {name: big_box, class: box, shape: cuboid, position: [0.431, 0.071], yaw: -35, size: [0.250, 0.180, 0.200],
     texture: textures/cc0/red_checked_tablecloth_384.jpg, mass: 0.40}
  - {name: wide_bowl, class: bowl, shape: cylinder, position: [0.338, -0.209], size: [0.180, 0.180, 0.060],
     texture: textures/cc0/cardboard_box_512.jpg, mass: 0.30}
  - {name: tall_bottle, class: bottle, shape: cylinder, position: [0.541, -0.153], size: [0.075, 0.075, 0.250],
     texture: textures/public_domain/Klimt_558x560.png, mass: 0.50}
  - {name: small_can, class: can, shape: cylinder, position: [0.265, 0.261], size: [0.050, 0.050, 0.070],
     texture: textures/cc0/rock01_512.jpg, mass: 0.35}
  - {name: dice, class: block, shape: cuboid, position: [0.543, -0.269], yaw: 45, size: [0.030, 0.030, 0.030],
     texture: textures/cc0/crate_384.jpg, mass: 0.08}
  - {name: tiny_block, class: block, shape: cuboid, position: [0.577, 0.250], yaw: 35, size: [0.025, 0.025, 0.025],
     texture: textures/cc0/marble_14_512.jpg, mass: 0.08}
