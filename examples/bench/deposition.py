# Benchmark: 10,000 spheres deposited in a box of five walls, settled, then timed over 1,000 steps.
# Uses only the documented Python API. Run with:
#   yade -n -x -j1 examples/bench/deposition.py [--spheres N] [--steps N] [--settle N] [--cache FILE] [--periodic]
# (--periodic: the four side walls replaced by a periodic cell of the same 0.4 x 0.4 section, the floor kept; the same
# packing from --cache gives the same bed, whose contacts with the side walls are then contacts across the cell)
# It prints steps/s, the number of contacts and ns per contact-step (figures in doc/performance.md).
import argparse
import os
import sys
import time

from yade import pack

ap = argparse.ArgumentParser(prog='deposition.py')
ap.add_argument('--spheres', type=int, default=10000)
ap.add_argument('--steps', type=int, default=1000, help='steps timed after settling')
ap.add_argument('--settle', type=int, default=20000, help='at most this many steps to settle')
ap.add_argument('--cache', default=None, help='sphere packing file: loaded if it exists (skips settling), else written after settling')
ap.add_argument('--extra-functors', action='store_true', help='add functors for shapes the scene does not have (facets, boxes)')
ap.add_argument('--law', default='cs', choices=('cs', 'viscel', 'mindlin', 'cohfrict'),
                help='contact law of the timed steps: Cundall-Strack (FrictMat), visco-elastic (ViscElMat: tc, en, et), Hertz-Mindlin '
                '(FrictMat, Ip2_FrictMat_FrictMat_MindlinPhys), cohesive-frictional with moments (CohFrictMat, ScGeom6D; no cohesion)')
ap.add_argument('--generic', action='store_true', help='the generic path only (InteractionLoop.sphereFastPath=False)')
ap.add_argument('--energy', action='store_true', help='track energies (O.trackEnergy) during the timed steps')
ap.add_argument('--no-timing', action='store_true', help='time only the whole run, with O.timingEnabled off')
ap.add_argument('--periodic', action='store_true', help='a periodic cell of 0.4 x 0.4 (and 1.5 times the height of the cloud) instead of the side walls (the floor wall kept)')
args = ap.parse_args(sys.argv[1:])

r = .01
# (the same normal stiffness for every law, about E r = 1e5 N/m at the bed's overlaps; the settled packing is Cundall-Strack's)
if args.law == 'viscel':
    # tc from kn = m* (pi^2 + ln^2 en) / tc^2 for m* = m/2 and kn = 1e5
    mStar = 2600 * 4 / 3. * pi * r ** 3 / 2
    mat = ViscElMat(tc=sqrt(mStar * (pi ** 2 + log(.3) ** 2) / 1e5), en=.3, et=.3, density=2600, frictionAngle=atan(.5))
elif args.law == 'cohfrict':
    mat = CohFrictMat(young=1e7, poisson=.25, density=2600, frictionAngle=atan(.5), isCohesive=False, momentRotationLaw=True, etaRoll=.1)
else:
    mat = FrictMat(young=1e7, poisson=.25, density=2600, frictionAngle=atan(.5))
O.materials.append(mat)
# box 0.4 x 0.4, open at the top: five walls (or a periodic cell and the floor)
height = args.spheres * (4 / 3. * pi * r ** 3) / .2 / (.4 * .4) + 2 * r  # a loose cloud (solid fraction 0.2, so that all spheres fit)
if args.periodic:
    O.periodic = True
    O.cell.setBox(.4, .4, 1.5 * height)  # (higher than the cloud: the spheres do not meet their images above)
    O.bodies.append(wall(0, axis=2))
else:
    O.bodies.append([wall(0, axis=0), wall(.4, axis=0), wall(0, axis=1), wall(.4, axis=1), wall(0, axis=2)])
sp = pack.SpherePack()
settled = bool(args.cache and os.path.exists(args.cache))
if settled:
    sp.load(args.cache)
else:
    sp.makeCloud((r, r, r), (.4 - r, .4 - r, height), rMean=r, num=args.spheres, seed=1)
sp.toSimulation()
bo1s, ig2s = [Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()]
if args.extra_functors:
    bo1s += [Bo1_Facet_Aabb(), Bo1_Box_Aabb()]
    ig2s += [Ig2_Facet_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()]
ip2s, law2s = [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]
if args.law == 'viscel':
    ip2s, law2s = [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]
elif args.law == 'mindlin':
    ip2s, law2s = [Ip2_FrictMat_FrictMat_MindlinPhys()], [Law2_ScGeom_MindlinPhys_Mindlin()]
elif args.law == 'cohfrict':
    ig2s[0] = Ig2_Sphere_Sphere_ScGeom6D()
    # (walls make ScGeom: their contacts take Cundall-Strack, which a CohFrictPhys is, by the nearest-base rule)
    ip2s, law2s = [Ip2_CohFrictMat_CohFrictMat_CohFrictPhys()], [Law2_ScGeom6D_CohFrictPhys_CohesionMoment(always_use_moment_law=True), Law2_ScGeom_FrictPhys_CundallStrack()]
O.engines = [
    ForceResetter(),
    InsertionSortCollider(bo1s, allowBiggerThanPeriod=args.periodic),
    InteractionLoop(ig2s, ip2s, law2s, sphereFastPath=not args.generic),
    NewtonIntegrator(gravity=(0, 0, -9.81), damping=0.4),
]
O.dt = .5 * PWaveTimeStep()
print('%d spheres, dt=%.3g s, %d threads, law %s%s' % (len(O.bodies) - (1 if args.periodic else 5), O.dt, O.numThreads, args.law, ', periodic' if args.periodic else ''))

t0 = time.time()
if not settled:
    chunk = 1000
    while O.iter < args.settle:
        O.run(chunk, True)
        if O.iter >= 3000 and unbalancedForce() < .01:
            break
    print('settled in %d steps (%.1f s), unbalanced force %.3g' % (O.iter, time.time() - t0, unbalancedForce()))
    if args.cache:
        sp.fromSimulation()
        sp.save(args.cache)
else:
    O.run(200, True)  # contacts form again from the saved positions
print('contacts before timing: %d' % O.interactions.countReal())

O.timingEnabled = not args.no_timing
O.trackEnergy = args.energy
t1 = time.time()
O.run(args.steps, True)
elapsed = time.time() - t1
c = O.interactions.countReal()
print('steps/s: %.1f' % (args.steps / elapsed))
print('contacts: %d' % c)
print('ns per contact-step: %.1f' % (elapsed / args.steps / max(c, 1) * 1e9))
from yade import wrapper
served = wrapper._fusedKernels()
print('fused kernels (contacts served one at a time, four at a time): ' + ', '.join('%s %d %d' % (k, a, b) for k, (a, b) in sorted(served.items()) if a + b))
if O.timingEnabled:
    from yade import timing
    timing.stats()
