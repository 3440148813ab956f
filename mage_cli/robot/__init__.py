"""`mage robot`: a Franka Panda in the pybullet appliance scene that runs plans with motion primitives."""
