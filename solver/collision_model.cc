// placeholder until the collision module lands
