"""Python-level parts of the renderer's settings (pkg/common/OpenGLRenderer): OpenGLRenderer.clipPlaneSe3, a list of
(position, orientation) pairs, kept in C++ as 7 numbers per plane."""
from yade import wrapper
from yade.minieigenHP import Quaternion, Vector3

_N = 3  # OpenGLRenderer::numClipPlanes


def _getClipPlaneSe3(self):
    d = self.clipPlaneSe3Data
    return [(Vector3(d[7 * i], d[7 * i + 1], d[7 * i + 2]), Quaternion(d[7 * i + 3], d[7 * i + 4], d[7 * i + 5], d[7 * i + 6]))
            for i in range(len(d) // 7)]


def _setClipPlaneSe3(self, planes):
    try:
        planes = list(planes)
    except TypeError:
        raise TypeError('OpenGLRenderer.clipPlaneSe3: expected a list of %d (Vector3, Quaternion) pairs, got %s' % (_N, type(planes).__name__))
    if len(planes) != _N:
        raise ValueError('OpenGLRenderer.clipPlaneSe3: expected %d (Vector3, Quaternion) pairs (one per clipping plane), got %d' % (_N, len(planes)))
    d = []
    for i, p in enumerate(planes):
        try:
            pos, ori = p
            pos, ori = Vector3(pos), Quaternion(ori)
        except Exception:
            raise TypeError('OpenGLRenderer.clipPlaneSe3[%d]: expected a (Vector3, Quaternion) pair, got %r' % (i, p))
        d += [pos[0], pos[1], pos[2], ori.w, ori.x, ori.y, ori.z]
    self.clipPlaneSe3Data = d


if hasattr(wrapper, 'OpenGLRenderer'):
    wrapper.OpenGLRenderer.clipPlaneSe3 = property(
        _getClipPlaneSe3, _setClipPlaneSe3,
        doc='Position and orientation of clipping planes\n\n:ydefault:`vector<Se3r>(numClipPlanes, Se3r(Vector3r::Zero(), Quaternionr::Identity()))`')
