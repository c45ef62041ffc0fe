"""Old class names: each, called, warns (DeprecationWarning) and builds the class it was renamed to or replaced by.

Scripts written for older versions of Yade use names such as ``InteractionDispatchers`` or ``GranularMat``; they are
in a script's namespace (``from yade.system import *``) and keep working::

    >>> m = GranularMat(density=1000)   # DeprecationWarning: GranularMat was renamed to FrictMat, update the script
    >>> type(m).__name__
    'FrictMat'

An old name whose current class is not in this version (a model that comes later) raises NotImplementedError naming
that class when called.
"""
import warnings

# old name -> the name it was given (which may itself be an old name: the chain is followed to a current class)
_deprecated = {
    'CapillaryCohesiveLaw': 'CapillaryLaw',
    'CapillaryLaw': 'Law2_ScGeom_CapillaryPhys_Capillarity',
    'CapillaryParameters': 'CapillaryPhys',
    'CentralGravityEngine': 'CentralConstantAccelerationEngine',
    'DirecResearchEngine': 'Disp2DPropLoadEngine',
    'ElasticContactInteraction': 'FrictPhys',
    'ElasticMat': 'ElastMat',
    'GLDrawCpmPhys': 'Gl1_CpmPhys',
    'GranularMat': 'FrictMat',
    'Ig2_ChainedCylinder_ChainedCylinder_ScGeom': 'Ig2_ChainedCylinder_ChainedCylinder_ScGeom6D',
    'Ig2_Sphere_Sphere_L3Geom_Inc': 'Ig2_Sphere_Sphere_L3Geom',
    'Ig2_Sphere_Sphere_L6Geom_Inc': 'Ig2_Sphere_Sphere_L6Geom',
    'Ig2_Wall_Sphere_L3Geom_Inc': 'Ig2_Wall_Sphere_L3Geom',
    'InteractionDispatchers': 'InteractionLoop',
    'InteractionGeometry': 'IGeom',
    'InteractionGeometryDispatcher': 'IGeomDispatcher',
    'InteractionGeometryFunctor': 'IGeomFunctor',
    'InteractionPhysics': 'IPhys',
    'InteractionPhysicsDispatcher': 'IPhysDispatcher',
    'InteractionPhysicsFunctor': 'IPhysFunctor',
    'InterpolatingSpiralEngine': 'InterpolatingHelixEngine',
    'Ip2_2xCohFrictMat_CohFrictPhys': 'Ip2_CohFrictMat_CohFrictMat_CohFrictPhys',
    'Ip2_2xCohFrictMat_NormalInelasticityPhys': 'Ip2_2xNormalInelasticMat_NormalInelasticityPhys',
    'Ip2_BMP_BMP_CSPhys': 'Ip2_2xFrictMat_CSPhys',
    'Ip2_FrictMat_FrictMat_CapillaryLawPhys': 'Ip2_FrictMat_FrictMat_CapillaryPhys',
    'Ip2_FrictMat_FrictMat_NormShearPhys': 'Ip2_FrictMat_FrictMat_FrictPhys',
    'Ip2_SimleViscoelasticMat_SimpleViscoelasticMat_SimpleViscoelasticPhys': 'Ip2_ViscElMat_ViscElMat_ViscElPhys',
    'JumpChangeSe3': 'StepDisplacer',
    'Law2_ScGeom_CohFrictPhys_CohesionMoment': 'Law2_ScGeom6D_CohFrictPhys_CohesionMoment',
    'Law2_ScGeom_CohFrictPhys_ElasticPlastic': 'Law2_ScGeom_CohFrictPhys_CohesionMoment',
    'Law2_ScGeom_FrictPhys_Basic': 'Law2_ScGeom_FrictPhys_CundallStrack',
    'Law2_ScGeom_NormalInelasticityPhys_NormalInelasticity': 'Law2_ScGeom6D_NormalInelasticityPhys_NormalInelasticity',
    'Law2_Spheres_Viscoelastic_SimpleViscoelastic': 'Law2_ScGeom_ViscElPhys_Basic',
    'MomentEngine': 'TorqueEngine',
    'NormalInelasticityLaw': 'Law2_ScGeom_NormalInelasticityPhys_NormalInelasticity',
    'NormalInteraction': 'NormPhys',
    'NormalShearInteraction': 'NormShearPhys',
    'OpenGLRenderingEngine': 'OpenGLRenderer',
    'PeriodicPythonRunner': 'PyRunner',
    'RockJointLawRelationships': 'Ip2_2xCohFrictMat_NormalInelasticityPhys',
    'SimpleElasticRelationships': 'Ip2_FrictMat_FrictMat_NormShearPhys',
    # (the original's table writes "Frictmat", a class that never existed; the old name it means is
    # Ip2_FrictMat_FrictMat_CapillaryLawPhys: see doc/decisions.md)
    'SimpleElasticRelationshipsWater': 'Ip2_FrictMat_FrictMat_CapillaryLawPhys',
    'SimpleViscoelasticMat': 'ViscElMat',
    'SimpleViscoelasticPhys': 'ViscElPhys',
    'SpiralEngine': 'HelixEngine',
    'SpiralInteractionLocator2d': 'HelixInteractionLocator2d',
    'Tetra2TetraBang': 'Ig2_Tetra_Tetra_TTetraGeom',
    'TetraAABB': 'Bo1_Tetra_Aabb',
    'TetraBang': 'TTetraGeom',
    'TetraLaw': 'TetraVolumetricLaw',
    'TetraMold': 'Tetra',
    'ef2_Spheres_Elastic_ElasticLaw': 'Law2_ScGeom_FrictPhys_Basic',
}


def currentName(old):
    """The current class name an old name stands for (following renames of renames)."""
    seen = []
    name = old
    while name in _deprecated:
        if name in seen:  # (cannot happen with the table above; a guard against a cycle added later)
            raise RuntimeError('yade.system: the renames of %s form a cycle: %s' % (old, ' -> '.join(seen + [name])))
        seen.append(name)
        name = _deprecated[name]
    return name


class DeprecatedClassName(object):
    """An old class name: calling it warns (DeprecationWarning) and builds the current class with the same arguments."""
    __slots__ = ('oldName', 'newName')

    def __init__(self, oldName, newName):
        self.oldName = oldName
        self.newName = newName

    @property
    def __name__(self):
        return self.oldName

    def currentClass(self):
        """The current class (raises NotImplementedError if it is not in this version)."""
        from yade import wrapper
        cls = getattr(wrapper, self.newName, None)
        if cls is None:
            raise NotImplementedError('%s was renamed to %s, which is not available in this version yet.' % (self.oldName, self.newName))
        return cls

    def __call__(self, *args, **kw):
        cls = self.currentClass()
        warnings.warn("Class `%s' was renamed to (or replaced by) `%s', update your code! (you can run 'yade --update script.py' to do "
                      "that automatically)" % (self.oldName, self.newName), DeprecationWarning, stacklevel=2)
        return cls(*args, **kw)

    def __instancecheck__(self, obj):
        try:
            return isinstance(obj, self.currentClass())
        except NotImplementedError:
            return False

    def __repr__(self):
        return '<deprecated class name %s, now %s>' % (self.oldName, self.newName)


def updateScripts(paths):
    """``yade --update FILE...``: replace every old class name (whole words) by its current name in the files; a file
    that changes is first copied to FILE~. Returns the exit status: 0, or 1 if a file could not be read or written."""
    import re
    import shutil
    pattern = re.compile(r'\b(' + '|'.join(sorted(_deprecated, key=len, reverse=True)) + r')\b')
    status = 0
    for path in paths:
        try:
            with open(path, encoding='utf-8', newline='') as f:
                text = f.read()
        except (OSError, UnicodeDecodeError) as e:
            print('yade --update: cannot read %s: %s' % (path, e))
            status = 1
            continue
        counts = {}

        def replace(m):
            counts[m.group(1)] = counts.get(m.group(1), 0) + 1
            return currentName(m.group(1))

        new = pattern.sub(replace, text)
        if new == text:
            print('%s: no deprecated class names' % path)
            continue
        try:
            shutil.copy2(path, path + '~')
            with open(path, 'w', encoding='utf-8', newline='') as f:
                f.write(new)
        except OSError as e:
            print('yade --update: cannot update %s: %s' % (path, e))
            status = 1
            continue
        print('Updated %s (%d replacements: %s; the old file is %s~)' % (
            path, sum(counts.values()), ', '.join('%s -> %s' % (o, currentName(o)) for o in sorted(counts)), path))
    return status


for _old in _deprecated:
    globals()[_old] = DeprecatedClassName(_old, currentName(_old))
del _old

__all__ = sorted(_deprecated)
