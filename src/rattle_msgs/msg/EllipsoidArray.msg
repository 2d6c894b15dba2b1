# The complete current obstacle set. Published latched; every change is a new message.
Header header              # stamp = sim time of the change; frame_id = world
uint32 revision            # increments with every change of the set
Ellipsoid[] ellipsoids     # every obstacle present now
