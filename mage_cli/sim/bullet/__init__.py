"""A pybullet twin of HAG appliances: procedural scenes (`scene`) and canonical renders (`render`)."""
