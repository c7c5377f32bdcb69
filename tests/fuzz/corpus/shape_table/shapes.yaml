# Class -> solid of the object map (SPEC 2.5): cuboid | cylinder.
# Read by slam/objects/shape_table.hpp. A class that is not listed gets its shape from the
# geometry of its points (circle fit vs rectangle fit on the top view).
classes:
  # cylinders
  cup: cylinder
  mug: cylinder
  bottle: cylinder
  can: cylinder
  bowl: cylinder
  jar: cylinder
  wine glass: cylinder
  vase: cylinder
  # cuboids
  box: cuboid
  block: cuboid
  book: cuboid
  keyboard: cuboid
  phone: cuboid
  cell phone: cuboid
  laptop: cuboid
  mouse: cuboid
  remote: cuboid
  tv: cuboid
  clock: cuboid
  scissors: cuboid
  toothbrush: cuboid
  teddy bear: cuboid
  banana: cuboid
  apple: cylinder
  orange: cylinder
  sandwich: cuboid
  cake: cuboid
  sports ball: cylinder
  potted plant: cuboid
  backpack: cuboid
  handbag: cuboid
  knife: cuboid
  fork: cuboid
  spoon: cuboid
  tetrapak: cuboid
  cereal box: cuboid
