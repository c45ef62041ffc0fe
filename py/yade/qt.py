"""The 3D view (yade.qt). This version has no view: the module imports everywhere (also without a display), the
renderer's settings can be set (:func:`Renderer` returns the :yref:`OpenGLRenderer` object, the ``Gl1_*`` classes
have their attributes), and each function that would show something prints one line saying that the view is not
available (once per function) and returns: ``View()`` gives a :class:`GLViewer` whose camera attributes can be set,
``views()`` lists those, ``close()`` forgets them. ``GLViewer.saveSnapshot`` and ``SnapshotEngine`` raise, since the
image files they promise cannot be made.
"""
import sys

from yade.minieigenHP import Vector3

_said = set()


def _notAvailable(what):
    if what not in _said:
        _said.add(what)
        print('yade.qt.%s: the 3D view is not available in this version; nothing is shown.' % what, file=sys.stderr)


_views = []
_renderer = None


class GLViewer(object):
    """A 3D view's settings (nothing is shown in this version). Made by :func:`View`."""
    __slots__ = ('axes', 'eyePosition', 'fps', 'grid', 'lookAt', 'ortho', 'scale', 'sceneRadius', 'screenSize',
                 'selection', 'timeDisp', 'upVector', 'viewDir', '_closed')

    def __init__(self, *args, **kw):
        raise RuntimeError('This class cannot be instantiated from Python')

    @classmethod
    def _make(cls):
        v = object.__new__(cls)
        v.axes = False
        v.eyePosition = Vector3(0, 0, 1)
        v.fps = False
        v.grid = (False, False, False)
        v.lookAt = Vector3(0, 0, 0)
        v.ortho = False
        v.scale = 1.0
        v.sceneRadius = 1.0
        v.screenSize = (550, 550)
        v.selection = -1
        v.timeDisp = 'rvi'
        v.upVector = Vector3(0, 1, 0)
        v.viewDir = Vector3(0, 0, -1)
        v._closed = False
        return v

    def center(self, median=True, suggestedRadius=-1.0):
        """Center view (does nothing: no view in this version)."""
        _notAvailable('GLViewer.center')

    def close(self):
        if self in _views:
            _views.remove(self)

    def fitAABB(self, mn, mx):
        _notAvailable('GLViewer.fitAABB')

    def fitSphere(self, center, radius):
        _notAvailable('GLViewer.fitSphere')

    def loadState(self, stateFilename='.qglviewer.xml'):
        _notAvailable('GLViewer.loadState')

    def saveState(self, stateFilename='.qglviewer.xml'):
        _notAvailable('GLViewer.saveState')

    def saveSnapshot(self, filename):
        raise RuntimeError('yade.qt.GLViewer.saveSnapshot: the 3D view is not available in this version; no image can be saved (%s).' % filename)

    def showEntireScene(self):
        _notAvailable('GLViewer.showEntireScene')

    def __repr__(self):
        return '<yade.qt.GLViewer (no 3D view in this version)>'


def View(timeout=5.0):
    """Create a new 3d view: here a :class:`GLViewer` holding camera settings, shown nowhere."""
    _notAvailable('View')
    v = GLViewer._make()
    _views.append(v)
    return v


def Controller():
    """The controller window: not available in this version (prints so, returns None)."""
    _notAvailable('Controller')


def Inspector():
    """The simulation inspector window: not available in this version (prints so, returns None)."""
    _notAvailable('Inspector')


def Renderer():
    """Return the active :yref:`OpenGLRenderer` object (its settings; nothing draws in this version)."""
    global _renderer
    if _renderer is None:
        from yade import wrapper
        _renderer = wrapper.OpenGLRenderer()
    return _renderer


def views():
    """A list of all open :class:`GLViewer` objects (those made by :func:`View` and not closed)."""
    return list(_views)


def close():
    """Close all views."""
    del _views[:]


def center(suggestedRadius=-1.0, gridOrigin=Vector3(0, 0, 0), suggestedCenter=Vector3(0, 0, 0), gridDecimalPlaces=4):
    """Center all views (nothing to center in this version)."""
    _notAvailable('center')


def centerValues():
    """The parameters of :func:`center` in use: zeros, as with the view closed."""
    return {'suggestedRadius': 0.0, 'gridOrigin': Vector3(0, 0, 0), 'suggestedCenter': Vector3(0, 0, 0), 'gridDecimalPlaces': 0}


# the original's functions live in yade.qt._GLViewer (the documentation names them so)
_GLViewer = sys.modules[__name__]
sys.modules[__name__ + '._GLViewer'] = _GLViewer


def SnapshotEngine(*args, **kw):
    """Periodic snapshots of the 3D view: not available in this version (raises)."""
    raise NotImplementedError('yade.qt.SnapshotEngine: snapshots of the 3D view are not available in this version yet.')
