# A rotating drum: a closed cylinder of facets turned about its horizontal axis by a RotationEngine, half filled with
# spheres that it carries up by friction until they roll back (the avalanche regime). Run with:
#   yade -n -x -j1 examples/kinematic/rotating-drum.py [--spheres N] [--steps N] [--rpm R]
# It prints the steps per second and the angle of the free surface (the dynamic angle of repose), measured from the
# spheres' centres, after the drum turned for a while.
import argparse
import math
import sys
import time

from yade import geom, pack

ap = argparse.ArgumentParser(prog='rotating-drum.py')
ap.add_argument('--spheres', type=int, default=3000)
ap.add_argument('--steps', type=int, default=30000)
ap.add_argument('--rpm', type=float, default=20.)
args = ap.parse_args(sys.argv[1:])

R, L, r = .1, .04, .003  # drum radius and length, sphere radius
mat = O.materials.append(FrictMat(young=1e6, poisson=.3, density=2600, frictionAngle=math.atan(.5)))
# the drum: axis along y (the cylinder's local z turned onto y), both ends closed
drum = O.bodies.append(geom.facetCylinder((0, 0, 0), R, L, orientation=Quaternion((1, 0, 0), math.pi / 2), segmentsNumber=40, wallMask=7, material=mat))
# the spheres: a loose cloud in the lower part of the drum's box, those inside the drum kept
sp = pack.SpherePack()
sp.makeCloud((-R + r, -L / 2 + r, -R + r), (R - r, L / 2 - r, R * .6), rMean=r, rRelFuzz=.2, num=args.spheres, seed=1)
inDrum = [(c, rad) for c, rad in sp if c[0] ** 2 + c[2] ** 2 < (R - rad) ** 2]
O.bodies.append([sphere(c, rad, material=mat) for c, rad in inDrum])
omega = args.rpm * 2 * math.pi / 60
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Facet_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Facet_Sphere_ScGeom()], [Ip2_FrictMat_FrictMat_FrictPhys()], [Law2_ScGeom_FrictPhys_CundallStrack()]),
    RotationEngine(ids=drum, rotationAxis=(0, 1, 0), angularVelocity=omega, rotateAroundZero=True, zeroPoint=(0, 0, 0), label='rotor'),
    NewtonIntegrator(gravity=(0, 0, -9.81), damping=.2),
]
O.dt = .5 * PWaveTimeStep()
print('%d spheres, %d facets, dt=%.3g s, %d threads, %.1f rpm' % (len(inDrum), len(drum), O.dt, O.numThreads, args.rpm))

t0 = time.time()
O.run(args.steps, True)
elapsed = time.time() - t0
print('steps/s: %.1f (%d steps, %.2f s of drum time, %.2f turns)' % (args.steps / elapsed, args.steps, O.time, O.time * omega / (2 * math.pi)))
print('contacts: %d' % O.interactions.countReal())

# the free surface: the highest sphere centres in vertical strips across the drum; their slope against x
strips = {}
for b in O.bodies:
    if isinstance(b.shape, Sphere):
        x, z = b.state.pos[0], b.state.pos[2]
        k = int((x + R) / (4 * r))
        if k not in strips or z > strips[k][1]:
            strips[k] = (x, z)
pts = [p for k, p in sorted(strips.items()) if abs(p[0]) < .5 * R]
n = len(pts)
if n >= 3:
    mx, mz = sum(p[0] for p in pts) / n, sum(p[1] for p in pts) / n
    slope = sum((p[0] - mx) * (p[1] - mz) for p in pts) / sum((p[0] - mx) ** 2 for p in pts)
    print('free surface angle: %.1f degrees' % math.degrees(math.atan(abs(slope))))
# the drum turned as prescribed: its facets' orientation is the rotation by omega t about y
q, want = O.bodies[drum[0]].state.ori, Quaternion((0, 1, 0), omega * O.time)
print('drum orientation off the prescribed rotation by %.2g rad' % (2 * math.acos(min(1., abs(q.dot(want))))))
