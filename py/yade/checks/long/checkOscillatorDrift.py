# A long run (1e7 steps, about a minute): a sphere resting on a wall under gravity, started with an overlap smaller
# than the static one (m g / k_n), so that it oscillates on the contact spring without leaving it, undamped. The
# leap-frog integrator keeps the energy's error bounded, without drift: O.energy.total() (kinetic + elastic + the work
# of gravity) stays within 0.75 w dt of the oscillation's energy (the largest kinetic energy seen) over the whole run,
# w = sqrt(k_n/m): the bookkeeping takes the kinetic energy from the mid-step velocity, half a step from the
# positions, an error of about w dt/2 of the oscillation's energy (doc/decisions.md, energy bookkeeping); and its
# departure in the last tenth of the run is not larger than 1.5 times the largest one of the first tenth.
import math
O.bodies.append(utils.wall((0, 0, 0), axis=2))
O.bodies.append(utils.sphere((0, 0, .1 - 2e-5), .1))
O.engines = [ForceResetter(), InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
             InteractionLoop([Ig2_Wall_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
             NewtonIntegrator(gravity=(0, 0, -9.81), damping=0)]
O.dt = .2 * utils.PWaveTimeStep()
O.trackEnergy = True
O.step()
e0 = O.energy.total()
wdt = math.sqrt(O.interactions[0, 1].phys.kn / O.bodies[1].state.mass) * O.dt
n, chunk = 10 ** 7, 10 ** 5
totals, kinetic = [], []
for k in range(n // chunk):
    O.run(chunk, True)
    totals.append(O.energy.total())
    kinetic.append(O.energy['kinetic'])
    if not O.interactions.countReal():
        raise YadeCheckError('the sphere left the wall at step %d (the set-up is wrong)' % O.iter)
scale = max(kinetic)
devs = [abs(t - e0) / scale for t in totals]
first, last = max(devs[:len(devs) // 10]), max(devs[-len(devs) // 10:])
print('energy departure: first tenth %.3g, last tenth %.3g, whole run %.3g (of %.3g J; w dt = %.3g)' % (first, last, max(devs), scale, wdt))
if max(devs) > .75 * wdt:
    raise YadeCheckError('the energy of an undamped oscillator moved by %.3g of its scale over 1e7 steps (bound %.3g)' % (max(devs), .75 * wdt))
if last > 1.5 * first + 1e-12:
    raise YadeCheckError('the energy error grows: %.3g in the first tenth, %.3g in the last' % (first, last))
