# A 3D body from a triangle mesh: a 20 degree V-hull segment (half beam 0.15 m, 0.3 m long)
# dropping into calm water at a constant 2 m/s.  The STL holds the quarter x >= 0, y >= 0
# (examples/make_vhull_stl.py wrote it); the tank's symmetry planes x = 0 and y = 0 mirror it.
#   sphstudy run examples/vhull3d.yaml --out vhull.nc
# Water escapes round the hull's ends as well as its chines, which a 2D section cannot show.
name: vhull3d
description: quarter of a 20 degree V-hull segment (STL) dropping at 2 m/s
dimension: 3
spacing: 0.01
water: {lo: [0.0, 0.0, -0.2], hi: [0.45, 0.45, 0.0]}
tank: {walls: [bottom, right, back], symmetry: [x, y]}
body:
  name: vhull
  shape: {mesh: vhull.stl, scale: 1.0}
  position: [0.0, 0.0, 0.0]
  motion: {velocity: [0.0, 0.0, -2.0]}
# on the bottom face at mid-length (y = 0) and near the hull's end, 0.05 and 0.10 m out
gauges:
  - {name: K05, position: [0.05, 0.0, 0.018199], on_body: true}
  - {name: K10, position: [0.1, 0.0, 0.036397], on_body: true}
  - {name: E05, position: [0.05, 0.12, 0.018199], on_body: true}
panels:
  - {name: K05, center: [0.05, 0.0, 0.018199], size: 0.03}
u_max: 8.63            # m/s: Wagner's 2D jet-root speed pi V / (2 tan beta)
end_time: 0.012        # s: before the 2D Wagner chine wetting at 17.4 ms
sample_rate: 10000
ratios: [1, 2]
solver: {alpha: 0.1, cavitation_pressure: 0.0}
