"""Choice of MuJoCo's offscreen OpenGL backend, made before ``mujoco`` is imported.

MuJoCo reads ``MUJOCO_GL`` once, when it is first imported, so :mod:`robochar.sim` calls :func:`configure_gl` before
importing it. A value already in the environment is always kept. Otherwise EGL is used when an EGL device can be
initialised (Mesa's software device works without a GPU or display), then OSMesa when its library is installed.
The probe uses ctypes only: it creates no context and costs about a millisecond.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys
import warnings

#: Backends in order of preference.
BACKENDS = ("egl", "osmesa")

_EGL_PLATFORM_DEVICE_EXT = 0x313F


def _egl_device_works() -> bool:
    """True when libEGL can enumerate a device and initialise a display on it (what MuJoCo's EGL context does)."""
    try:
        egl = ctypes.CDLL("libEGL.so.1")
    except OSError:
        return False
    get_proc = egl.eglGetProcAddress
    get_proc.restype = ctypes.c_void_p
    get_proc.argtypes = [ctypes.c_char_p]
    query_ptr = get_proc(b"eglQueryDevicesEXT")
    display_ptr = get_proc(b"eglGetPlatformDisplayEXT")
    if not query_ptr or not display_ptr:
        return False
    query_devices = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int, ctypes.POINTER(ctypes.c_void_p),
                                     ctypes.POINTER(ctypes.c_int))(query_ptr)
    get_display = ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_uint, ctypes.c_void_p, ctypes.c_void_p)(display_ptr)
    devices = (ctypes.c_void_p * 8)()
    count = ctypes.c_int(0)
    if not query_devices(8, devices, ctypes.byref(count)) or count.value < 1:
        return False
    egl.eglInitialize.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_int)]
    egl.eglTerminate.argtypes = [ctypes.c_void_p]
    for i in range(count.value):
        display = get_display(_EGL_PLATFORM_DEVICE_EXT, devices[i], None)
        if not display:
            continue
        major, minor = ctypes.c_int(), ctypes.c_int()
        if egl.eglInitialize(display, ctypes.byref(major), ctypes.byref(minor)):
            egl.eglTerminate(display)
            return True
    return False


def _osmesa_available() -> bool:
    return ctypes.util.find_library("OSMesa") is not None


def choose_gl_backend() -> str | None:
    """Return the first working backend of :data:`BACKENDS`, or None when none works (physics still runs)."""
    if _egl_device_works():
        return "egl"
    if _osmesa_available():
        return "osmesa"
    return None


def configure_gl() -> str | None:
    """Set ``MUJOCO_GL`` (and ``PYOPENGL_PLATFORM``) if unset; return the backend in effect.

    Returns:
        The value of ``MUJOCO_GL`` after the call, or None when no offscreen backend was found.
    """
    current = os.environ.get("MUJOCO_GL")
    if current:
        os.environ.setdefault("PYOPENGL_PLATFORM", current if current in BACKENDS else "")
        if not os.environ["PYOPENGL_PLATFORM"]:
            del os.environ["PYOPENGL_PLATFORM"]
        return current
    backend = choose_gl_backend()
    if "mujoco" in sys.modules:
        warnings.warn("mujoco was imported before robochar.sim with MUJOCO_GL unset, so offscreen rendering may "
                      f"fail; import robochar.sim first or set MUJOCO_GL={backend or 'egl'} in the environment",
                      RuntimeWarning, stacklevel=3)
    if backend is not None:
        os.environ["MUJOCO_GL"] = backend
        os.environ.setdefault("PYOPENGL_PLATFORM", backend)
    return backend
