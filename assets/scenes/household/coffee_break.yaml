# Household scene: a coffee break on a real desk photo (TUM fr1). Two mugs with handles
# turned different ways, a beer mug, a plastic cup with a sugar jar 2 mm beside it, a small
# plastic box and a jelly box: the handles stick out of the cylinders.
# World frame = the arm base frame (x away from the arm, z up, metres); angles in degrees.
# Format: docs/formats.md. Meshes: assets/models/household (LICENSE.md there).
desk:
  size: [0.6, 0.8]          # x (away from the arm) by y, m
  centre: [0.40, 0.0]       # centre of the top surface in the world, m
  height: 0.0               # the arm stands on the desk surface
  thickness: 0.03
  texture: textures/tum_desk/tum_fr1_xyz_1305031102.175304.png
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
  # handle towards +x
  - {name: mug_klimt, class: cup, mesh: models/household/own/mug/mug.obj, shape: cylinder,
     position: [0.340, -0.120], texture: textures/public_domain/Klimt_558x560.png, mass: 0.35}
  # handle towards the arm's left
  - {name: mug_blue, class: cup, mesh: models/household/own/mug/mug.obj, shape: cylinder,
     position: [0.470, -0.020], yaw: 135, colour: [0.35, 0.50, 0.90], mass: 0.35}
  - {name: beer_mug, class: cup, mesh: models/household/cc0/beerGlass/beerGlass.obj, scale: 0.008, up: y, shape: cylinder,
     position: [0.570, -0.220], colour: [1.0, 0.80, 0.40], mass: 0.60}
  - {name: plastic_cup, class: cup, mesh: models/household/cc0/plasticCup/plasticCup.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.300, 0.100], colour: [1, 1, 1], mass: 0.02}
  # 2 mm from the plastic cup
  - {name: sugar_jar, class: jar, mesh: models/household/cc0/cosmeticsPot/cosmeticsPot.obj, scale: 0.01, up: y, shape: cylinder,
     position: [0.380, 0.100], colour: [1, 1, 1], mass: 0.10}
  # open plastic box, 13 x 10 x 5 cm
  - {name: small_box, class: box, mesh: models/household/cc0/box/box.obj, scale: 0.0015, up: y, shape: cuboid,
     position: [0.560, 0.200], yaw: 20, colour: [1, 1, 1], mass: 0.20}
  - {name: biscuit_box, class: box, mesh: models/household/ycb/YcbGelatinBox/textured_simple_reoriented.obj, shape: cuboid,
     position: [0.620, 0.030], colour: [1.0, 0.35, 0.40], mass: 0.10}
