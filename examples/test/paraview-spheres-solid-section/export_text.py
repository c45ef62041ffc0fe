# Spheres written to a text file with export.textExt (position, radius and further attributes), then converted to
# legacy VTK files for Paraview: all the spheres (export.text2vtk) and their section by a plane
# (export.text2vtkSection). In Paraview, show the points with the "Point Gaussian" representation (or a Glyph
# filter, sphere glyphs scaled by "radius"); color them by any of the exported attributes.
from yade import export, pack

O.bodies.append(pack.regularHexa(pack.inSphere((0, 0, 0), 1), radius=.1, gap=0, color=(0, 0, 1)))
for b in O.bodies:
    b.state.vel = Vector3(-b.state.pos[1], b.state.pos[0], 0)  # a rotation about z, as something to look at

# the last comment line names the columns of the attrs: 1 word for a scalar, 3 for a vector, 9 for a matrix
export.textExt('spheres.txt', format='x_y_z_r_attrs', comment='spheres of a ball rotating about z\n#dist vx vy vz',
               attrs=['b.state.pos.norm()', 'b.state.vel'])
export.text2vtk('spheres.txt', 'spheres.vtk', comment='a ball of spheres')
export.text2vtkSection('spheres.txt', 'section.vtk', point=(0, 0, 0), normal=(0, 0, 1))
print('%d spheres written to spheres.txt, spheres.vtk and their section by the plane z=0 to section.vtk' % len(O.bodies))
