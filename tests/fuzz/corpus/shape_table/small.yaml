classes:
  cup: cylinder
  book: cuboid
  "cell phone": cuboid
