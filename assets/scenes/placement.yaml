# Placement scene (issue 8): two small blocks, three cups of clearly different volumes and
# three bottles of clearly different heights, within the MICO's comfortable reach, with the
# middle of the desk (x 0.26-0.40 m) left free to line things up.
# Cups by volume: cup_small 198 cm^3 < cup_mid 398 cm^3 < cup_large 681 cm^3; bottles by
# height: 15 < 20 < 25 cm. Neither row starts in order (left to right as seen from the arm,
# i.e. decreasing y: cups mid, large, small; bottles tall, short, mid).
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Used by `activemap place` (docs/grasping.md, "Placement").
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
  - {name: cup_mid, class: cup, shape: cylinder, position: [0.46, 0.30], size: [0.075, 0.075, 0.090],
     texture: textures/public_domain/Klimt_558x560.png, mass: 0.18}
  - {name: cup_large, class: cup, shape: cylinder, position: [0.45, 0.165], size: [0.085, 0.085, 0.120],
     texture: textures/cc0/marble_14_512.jpg, mass: 0.25}
  - {name: cup_small, class: cup, shape: cylinder, position: [0.46, 0.04], size: [0.060, 0.060, 0.070],
     texture: textures/public_domain/starry_night.jpg, mass: 0.12}
  - {name: bottle_tall, class: bottle, shape: cylinder, position: [0.46, -0.09], size: [0.065, 0.065, 0.250],
     texture: textures/cc0/rock01_512.jpg, mass: 0.40}
  - {name: bottle_short, class: bottle, shape: cylinder, position: [0.48, -0.21], size: [0.065, 0.065, 0.150],
     texture: textures/cc0/fabric_plain001_700.jpg, mass: 0.30}
  - {name: bottle_mid, class: bottle, shape: cylinder, position: [0.45, -0.33], size: [0.065, 0.065, 0.200],
     texture: textures/cc0/crate_384.jpg, mass: 0.35}
  - {name: block_a, class: block, shape: cuboid, position: [0.28, 0.32], yaw: 20, size: [0.035, 0.035, 0.035],
     texture: textures/cc0/wood_013_color_512.jpg, mass: 0.05}
  - {name: block_b, class: block, shape: cuboid, position: [0.24, -0.28], yaw: -25, size: [0.035, 0.035, 0.035],
     texture: textures/cc0/bread_512.jpg, mass: 0.05}
