# A first scene: materials, spheres, a facet and a wall, built with the documented utils functions.
# Run it with:  yade -n -x examples/hello-scene.py
O.materials.append(FrictMat(young=1e7, poisson=.25, density=2600, frictionAngle=atan(.5), label='granite'))

ids = O.bodies.append([sphere((0, 0, z), .1) for z in (0, .25, .5)])
O.bodies.append(facet([(-1, -1, -.2), (1, -1, -.2), (0, 1, -.2)]))
O.bodies.append(wall(-.5, axis=2))

print('bodies:', len(O.bodies), 'with ids', ids, 'for the spheres')
for b in O.bodies:
    print('  #%d %-6s at %s, mass %.4g kg, dynamic=%s, material %s' % (
        b.id, b.shape.name, b.state.pos, b.state.mass, b.dynamic, b.mat.label))
print('P-wave time step of the spheres: %.4g s' % PWaveTimeStep())
O.dt = .5 * PWaveTimeStep()
O.run(10, True)
print('ran %d steps, virtual time %.4g s' % (O.iter, O.time))
print('scene id tag:', O.tags['id'])
