# The energy balance of a closed box: the 100 spheres of data/100spheres (found through checksPath) in a box of six
# walls, thrown with deterministic velocities, no gravity, no friction, no damping: nothing dissipates, so
# O.energy.total() (kinetic + elastic potential) stays at its initial value. Tolerance: 5e-3 of the initial kinetic
# energy over 20,000 steps at 0.1 of the P-wave step (the leap-frog's error is bounded; measured 1.2e-3 at 0.1).
import math
sp = pack.SpherePack()
sp.load(checksPath + '/data/100spheres')
if len(sp) != 100:
    raise YadeCheckError('data/100spheres holds %d spheres, not 100' % len(sp))
O.materials.append(FrictMat(young=1e7, poisson=.3, density=2600, frictionAngle=0))
O.bodies.append([utils.wall(0, axis=k) for k in range(3)] + [utils.wall(1, axis=k) for k in range(3)])
sp.toSimulation()
for b in O.bodies:
    if isinstance(b.shape, Sphere):
        i = b.id
        b.state.vel = (math.sin(1.7 * i), math.cos(2.3 * i), math.sin(.9 * i + 1))
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()],
                             [Law2_ScGeom_FrictPhys_CundallStrack()]),
             NewtonIntegrator(damping=0, gravity=(0, 0, 0))]
O.dt = .1 * utils.PWaveTimeStep()
O.trackEnergy = True
O.step()
e0 = O.energy.total()
worst = 0
for k in range(20):
    O.run(1000, True)
    worst = max(worst, abs(O.energy.total() - e0) / e0)
print('largest departure of the total energy: %.3g of the initial' % worst)
if not worst < 5e-3:
    raise YadeCheckError('the total energy moved by %.3g of its initial value (more than 5e-3) without dissipation' % worst)
if O.interactions.countReal() == 0 and utils.kineticEnergy() == e0:
    raise YadeCheckError('nothing happened: no contacts formed')
