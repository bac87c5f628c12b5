"""Development tools of raptor_viz, not installed with the package and not used by any
node: the mesh generator, the symbolic D-H derivation, the reach search, and the
offscreen X server and pixel checks of the rendering tests. May import raptor_viz."""
