# A circular cylinder (R = 0.1 m) entering calm water at a constant 3 m/s: the classic
# slamming case, half model against a symmetry plane at x = 0.  Its slamming coefficient
# C_s = F / (1/2 rho V^2 D) over the early entry lies between von Karman's pi and Wagner's
# 2 pi (sphstudy.theory; benchmarks/scene_files.py compares them).
#   sphstudy run examples/cylinder.yaml --out cylinder.nc
# The shape is the half disc in its own frame (centre at the origin, 48 edges on the half
# circle: they depart from the circle by R (1 - cos(pi/96)) = 0.05 mm, far below a spacing);
# position puts the lowest point on the calm surface at t = 0.
name: cylinder
description: circular cylinder R = 0.1 m entering at 3 m/s
dimension: 2
spacing: 0.002
water: {lo: [0.0, -0.4], hi: [0.6, 0.0]}
tank: {walls: [bottom, right], symmetry: [x]}
body:
  name: cylinder
  shape:
    polygon: [
    [0, -0.1], [0.00654, -0.099786], [0.013053, -0.099144], [0.019509, -0.098079],
    [0.025882, -0.096593], [0.032144, -0.094693], [0.038268, -0.092388], [0.044229, -0.089687],
    [0.05, -0.086603], [0.055557, -0.083147], [0.060876, -0.079335], [0.065935, -0.075184],
    [0.070711, -0.070711], [0.075184, -0.065935], [0.079335, -0.060876], [0.083147, -0.055557],
    [0.086603, -0.05], [0.089687, -0.044229], [0.092388, -0.038268], [0.094693, -0.032144],
    [0.096593, -0.025882], [0.098079, -0.019509], [0.099144, -0.013053], [0.099786, -0.00654],
    [0.1, 0], [0.099786, 0.00654], [0.099144, 0.013053], [0.098079, 0.019509],
    [0.096593, 0.025882], [0.094693, 0.032144], [0.092388, 0.038268], [0.089687, 0.044229],
    [0.086603, 0.05], [0.083147, 0.055557], [0.079335, 0.060876], [0.075184, 0.065935],
    [0.070711, 0.070711], [0.065935, 0.075184], [0.060876, 0.079335], [0.055557, 0.083147],
    [0.05, 0.086603], [0.044229, 0.089687], [0.038268, 0.092388], [0.032144, 0.094693],
    [0.025882, 0.096593], [0.019509, 0.098079], [0.013053, 0.099144], [0.00654, 0.099786],
    [0, 0.1]]
  position: [0.0, 0.1]
  motion: {velocity: [0.0, -3.0]}
# at 0, 10, 20 and 30 degrees from the lowest point
gauges:
  - {name: A0, position: [0.0, 0.0], on_body: true}
  - {name: A10, position: [0.017365, 0.001519], on_body: true}
  - {name: A20, position: [0.034202, 0.006031], on_body: true}
  - {name: A30, position: [0.05, 0.013397], on_body: true}
u_max: 20.0            # m/s: the wetted half-width's speed sqrt(R V / t) at a penetration of 2 % of R
end_time: 0.01         # s: a penetration of 0.3 R
sample_rate: 20000
ratios: [1, 2]
solver: {alpha: 0.1, cavitation_pressure: 0.0}
