# A script written the original's way, run unchanged: no imports, the default engines (their labels are globals),
# math.pi, time.strftime, SpherePack() and the renderer's settings as the documentation's scripts use them.
#   yade -n -x examples/original-style/gravity-deposition.py
O.bodies.append(geom.facetBox((.5, .5, .5), (.5, .5, .5), wallMask=31))
sp = SpherePack()
sp.makeCloud((0, 0, 0), (1, 1, 1), rMean=.05, rRelFuzz=.5, seed=1)
sp.toSimulation()
newton.gravity = (0, 0, -9.81)  # the default engines: NewtonIntegrator(label='newton')
newton.damping = .4
Gl1_Sphere.stripes = True       # the view's settings are accepted (there is no view here)
O.tags['started'] = time.strftime('%Y-%m-%d %H:%M:%S')
volume = sum(4 / 3. * math.pi * b.shape.radius ** 3 for b in O.bodies if isinstance(b.shape, Sphere))
print('%d spheres, %.4f m3 of solid, dt=%.3g s from the time stepper' % (len([b for b in O.bodies if isinstance(b.shape, Sphere)]), volume, O.dt))
O.run(4000, True)
print('after %d steps (t=%.3f s): unbalanced force %.3f, %d contacts' % (O.iter, O.time, unbalancedForce(), O.interactions.countReal()))
