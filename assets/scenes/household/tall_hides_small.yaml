# Household scene: tall objects in front of small ones. Seen from the arm's side a milk
# carton hides a foam brick 5 mm behind it, a cracker box a potted-meat can, a yogurt bottle a
# cosmetics jar, a mustard bottle a wooden figure; a soup can stands alone near the arm.
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Meshes: assets/models/household (LICENSE.md there).
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/tum_desk/tum_fr2_desk_slambook2_ch11_1.png
  texture_tile: 0          # m per texture repeat (0: the photo stretched once over the desk)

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
  # 2 l carton, 26.5 cm tall
  - {name: milk_carton, class: box, mesh: models/household/cc0/tetrapak/tetrapak.obj, scale: 0.01, up: y, shape: cuboid,
     position: [0.400, 0.000], colour: [1, 1, 1], mass: 1.00}
  # 5 mm behind the carton, half of it hidden from the arm
  - {name: foam_brick, class: block, mesh: models/household/ycb/YcbFoamBrick/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.480, -0.035], yaw: 20, colour: [1.0, 0.30, 0.25], mass: 0.03}
  - {name: cracker_box, class: box, mesh: models/household/ycb/YcbCrackerBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.360, -0.200], texture: textures/cc0/cardboard_box_512.jpg, mass: 0.41}
  # behind the cracker box, 1.3 cm
  - {name: meat_can, class: can, mesh: models/household/ycb/YcbPottedMeatCan/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.460, -0.200], yaw: 34, colour: [0.45, 0.55, 1.0], mass: 0.37}
  - {name: yogurt, class: bottle, mesh: models/household/cc0/yogurtBottle/yogurtBottle.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.380, 0.200], colour: [1, 1, 1], mass: 0.50}
  - {name: face_cream, class: jar, mesh: models/household/cc0/cosmeticsPot/cosmeticsPot.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.470, 0.210], colour: [1, 1, 1], mass: 0.10}
  - {name: mustard, class: bottle, mesh: models/household/ycb/YcbMustardBottle/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.535, 0.095], colour: [1.0, 0.85, 0.15], mass: 0.60}
  - {name: wood_figure, class: toy, mesh: models/household/cc0/woodToy/woodToy.obj, scale: 0.01, up: y, shape: cuboid,
     position: [0.625, 0.125], yaw: 10, colour: [1, 1, 1], mass: 0.10}
  - {name: soup_can, class: can, mesh: models/household/ycb/YcbTomatoSoupCan/textured_simple_reoriented.obj, shape: cylinder,
     position: [0.260, 0.060], texture: textures/cc0/red_checked_tablecloth_384.jpg, mass: 0.35}
