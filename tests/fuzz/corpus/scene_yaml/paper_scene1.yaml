# Paper scene 1: four objects spread over the desk.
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
  - {name: book1, class: book, shape: cuboid, position: [0.368, 0.119], yaw: 10, size: [0.150, 0.210, 0.030],
     texture: textures/cc0/red_checked_tablecloth_384.jpg, mass: 0.50}
  - {name: box1, class: box, shape: cuboid, position: [0.485, -0.173], size: [0.160, 0.070, 0.220],
     texture: textures/cc0/cardboard_box_512.jpg, mass: 0.40}
  - {name: cup1, class: cup, shape: cylinder, position: [0.572, -0.000], size: [0.080, 0.080, 0.100],
     texture: textures/public_domain/Klimt_558x560.png, mass: 0.15}
  - {name: can1, class: can, shape: cylinder, position: [0.257, -0.160], size: [0.066, 0.066, 0.120],
     texture: textures/cc0/rock01_512.jpg, mass: 0.35}
