# Chung & Ooi (Granular Matter 13, 2011), test 1: two equal glass spheres in a head-on elastic impact (R = 0.01 m,
# E = 48 GPa, nu = 0.2, rho = 2800 kg/m3, 10 m/s each way), Law2_ScGeom_MindlinPhys_Mindlin against Hertz's closed
# forms: with E* = E/(2(1-nu^2)), R* = R/2, m* = m/2 and the relative speed v, the largest overlap
# (15 m* v^2/(16 E* sqrt(R*)))^(2/5), the peak force 4/3 E* sqrt(R*) d^(3/2) and the contact time
# 2.87 (m*^2/(R* E*^2 v))^(1/5). Tolerance: 1 % at 0.1 of the P-wave step.
from math import pi, sqrt
R, E, nu, rho, v0 = .01, 48e9, .2, 2800., 10.
O.materials.append(FrictMat(young=E, poisson=nu, density=rho, frictionAngle=0))
O.bodies.append([utils.sphere((-R - 1e-6, 0, 0), R), utils.sphere((R + 1e-6, 0, 0), R)])
O.bodies[0].state.vel, O.bodies[1].state.vel = (v0, 0, 0), (-v0, 0, 0)
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_MindlinPhys()], [Law2_ScGeom_MindlinPhys_Mindlin()]),
             NewtonIntegrator(damping=0, gravity=(0, 0, 0))]
O.dt = .1 * utils.PWaveTimeStep()
m = rho * 4 / 3. * pi * R ** 3
Es, Rs, ms, v = E / (2 * (1 - nu ** 2)), R / 2, m / 2, 2 * v0
dMax = (15 * ms * v ** 2 / (16 * Es * sqrt(Rs))) ** .4
fMax = 4 / 3. * Es * sqrt(Rs) * dMax ** 1.5
tc = 2.87 * (ms ** 2 / (Rs * Es ** 2 * v)) ** .2
peak, steps, started = 0, 0, False
for i in range(20000):
    O.step()
    I = O.interactions[0, 1] if O.interactions.has(0, 1) else None
    if I is not None and I.isReal and I.geom.penetrationDepth > 0:
        started = True
        steps += 1
        peak = max(peak, I.phys.normalForce.norm())
    elif started:
        break
duration = steps * O.dt
print('peak force %.6g N (Hertz %.6g), contact time %.6g s (Hertz %.6g)' % (peak, fMax, duration, tc))
if abs(peak / fMax - 1) > .01:
    raise YadeCheckError('peak force %g N, Hertz gives %g N (more than 1 %% apart)' % (peak, fMax))
if abs(duration / tc - 1) > .01:
    raise YadeCheckError('contact time %g s, Hertz gives %g s (more than 1 %% apart)' % (duration, tc))
rebound = O.bodies[1].state.vel[0] - O.bodies[0].state.vel[0]
if abs(rebound / v - 1) > 1e-3:  # (elastic: the relative speed comes back)
    raise YadeCheckError('relative speed after the impact %g m/s, before %g m/s' % (rebound, v))
