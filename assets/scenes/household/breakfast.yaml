# Household scene: breakfast on a checked tablecloth. A cereal box and a milk carton stand
# 3 mm apart (each hides the other's side), a jelly box hides behind the carton 4 cm from
# the far desk edge, a mug with its handle towards the arm, a jam jar, a yogurt bottle and a
# plastic cup of juice.
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Meshes: assets/models/household (LICENSE.md there).
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/cc0/red_checked_tablecloth_384.jpg
  texture_tile: 0.8        # m per texture repeat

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
  # YCB cracker box, long side along y
  - {name: cereal_box, class: box, mesh: models/household/ycb/YcbCrackerBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.520, 0.100], texture: textures/cc0/cardboard_box_512.jpg, mass: 0.41}
  # 3 mm from the cereal box (1 l carton)
  - {name: milk_carton, class: box, mesh: models/household/cc0/tetrapak/tetrapak.obj, scale: 0.0075, up: y, shape: cuboid,
     position: [0.520, -0.021], colour: [1, 1, 1], mass: 1.00}
  # behind the carton from the arm; 4 cm from the far edge
  - {name: jelly_box, class: box, mesh: models/household/ycb/YcbGelatinBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.625, -0.040], colour: [1.0, 0.35, 0.40], mass: 0.10}
  # our mug, handle towards -y
  - {name: coffee_mug, class: cup, mesh: models/household/own/mug/mug.obj, shape: cylinder,
     position: [0.360, 0.050], yaw: -90, texture: textures/public_domain/Klimt_558x560.png, mass: 0.35}
  - {name: yogurt, class: bottle, mesh: models/household/cc0/yogurtBottle/yogurtBottle.obj, scale: 0.008, up: y, shape: cylinder,
     position: [0.400, -0.150], colour: [1, 1, 1], mass: 0.50}
  - {name: jam_jar, class: jar, mesh: models/household/cc0/cosmeticsPot/cosmeticsPot.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.300, -0.060], colour: [0.95, 0.80, 0.55], mass: 0.10}
  - {name: juice_cup, class: cup, mesh: models/household/cc0/plasticCup/plasticCup.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.300, 0.200], colour: [1, 1, 1], mass: 0.02}
