# Household scene: a pantry row along the far desk edge. Seven cans, boxes and bottles
# stand side by side 2-4 mm apart (true footprints), their backs 4 cm from the far edge; a yogurt bottle and a
# cosmetics jar in front hide parts of the row from the arm's side.
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Meshes: assets/models/household (LICENSE.md there).
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/cc0/marble_14_512.jpg
  texture_tile: 0.3        # m per texture repeat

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
  - {name: soup_can, class: can, mesh: models/household/ycb/YcbTomatoSoupCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.626, -0.300], texture: textures/cc0/red_checked_tablecloth_384.jpg, mass: 0.35}
  # 4 mm from the soup can
  - {name: chef_can, class: can, mesh: models/household/ycb/YcbMasterChefCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.609, -0.213], colour: [0.50, 0.65, 1.0], mass: 0.41}
  # rectangular can, long side along y, 2-3 mm gaps; class can (a cylinder to the shape table), true solid a cuboid
  - {name: meat_can, class: can, mesh: models/household/ycb/YcbPottedMeatCan/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.631, -0.109], yaw: 124, colour: [0.45, 0.55, 1.0], mass: 0.37}
  # thin side along y, 2 mm from the mustard's true cylinder (the oval bottle itself is 2 cm away)
  - {name: jelly_box, class: box, mesh: models/household/ycb/YcbGelatinBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.624, -0.040], yaw: -41, colour: [1.0, 0.35, 0.40], mass: 0.10}
  - {name: mustard, class: bottle, mesh: models/household/ycb/YcbMustardBottle/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.612, 0.025], colour: [1.0, 0.85, 0.15], mass: 0.60}
  - {name: milk_carton, class: box, mesh: models/household/cc0/tetrapak/tetrapak.obj, scale: 0.009, up: y, shape: cuboid,
     position: [0.617, 0.119], colour: [1, 1, 1], mass: 1.00}
  - {name: cracker_box, class: box, mesh: models/household/ycb/YcbCrackerBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.624, 0.246], texture: textures/cc0/cardboard_box_512.jpg, mass: 0.41}
  # in front of the jelly box and the mustard
  - {name: yogurt, class: bottle, mesh: models/household/cc0/yogurtBottle/yogurtBottle.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.480, 0.000], colour: [1, 1, 1], mass: 0.50}
  - {name: face_cream, class: jar, mesh: models/household/cc0/cosmeticsPot/cosmeticsPot.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.400, -0.220], colour: [1, 1, 1], mass: 0.10}
