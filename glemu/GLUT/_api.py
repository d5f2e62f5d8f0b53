"""GLUT's entry points (freeglut 3.4 with PyOpenGL's calling conventions).

On the desktop (:mod:`._desktop`) the window-system calls act on the windows; offscreen,
those a headless run cannot honour (resizing, full screen, cursors, icons, overlays) are
accepted and recorded or ignored. See :mod:`._session` for the loop.
"""

# ruff: noqa: N802, N803 - GLUT's names

from __future__ import annotations

import heapq
import time
from collections.abc import Callable
from typing import Any

from . import constants as C
from ._session import (
    FREEGLUT_VERSION,
    GLUT_VERSION,
    SCREEN_MM,
    SCREEN_SIZE,
    SESSION,
    GLUTError,
    Menu,
    Window,
)

MAX_MENU_BUTTONS = 5  # freeglut's FREEGLUT_MAX_MENUS


def _int(name: str, what: str, value: Any) -> int:
    """An integer argument, as ctypes takes it: numbers only, never text."""
    try:
        if isinstance(value, str | bytes):
            raise TypeError
        return int(value)
    except (TypeError, ValueError):
        raise TypeError(
            f"{name}: {what} must be an integer, not {type(value).__name__} {value!r}"
        ) from None


def _text(value: Any) -> str:
    return value.decode("latin-1") if isinstance(value, bytes | bytearray) else str(value)


def _window(name: str, window_id: Any) -> Window:
    SESSION.require_init(name)
    window = SESSION.windows.get(_int(name, "the window", window_id))
    if window is None:
        raise GLUTError(f"{name}: there is no window {window_id}")
    return window


# -- initialization ----------------------------------------------------------------------


def glutInit(*args: Any) -> list[str]:
    """Start GLUT; takes ``sys.argv`` (or nothing) and returns the arguments it left, as
    PyOpenGL's does. freeglut's own options (``-display`` and the like) are removed."""
    if SESSION.initialized:
        raise GLUTError("illegal glutInit() reinitialization attempt")
    argv = [
        _text(a)
        for a in (args[0] if len(args) == 1 and not isinstance(args[0], str | bytes) else args)
    ]
    left: list[str] = []
    skip = 0
    for i, arg in enumerate(argv):
        if skip:
            skip -= 1
        elif arg in ("-display", "-geometry"):
            skip = 1
            if arg == "-geometry" and i + 1 < len(argv):
                _geometry(argv[i + 1])
        elif arg not in ("-direct", "-indirect", "-iconic", "-gldebug", "-sync"):
            left.append(arg)
    SESSION.initialized = True
    SESSION.program_name = argv[0] if argv else "foo"  # PyOpenGL's when given none
    SESSION.start = time.monotonic()
    return left


def _geometry(text: str) -> None:
    """-geometry WxH+X+Y, as freeglut reads it for the first window."""
    size, _, rest = text.partition("+")
    if "x" in size:
        width, height = size.split("x", 1)
        SESSION.init_size = (int(width), int(height))
    if rest:
        x, _, y = rest.partition("+")
        SESSION.init_position = (int(x), int(y or 0))


def glutInitDisplayMode(mode: Any) -> None:
    SESSION.init_mode = _int("glutInitDisplayMode", "the mode", mode)


def glutInitDisplayString(text: Any) -> None:
    """The words of the display string that change the mode; the rest need nothing."""
    mode = C.GLUT_RGBA
    for word in _text(text).split():
        name = word.split("=")[0].split("<")[0].split(">")[0]
        mode |= {
            "double": C.GLUT_DOUBLE,
            "depth": C.GLUT_DEPTH,
            "stencil": C.GLUT_STENCIL,
            "alpha": C.GLUT_ALPHA,
            "acc": C.GLUT_ACCUM,
            "samples": C.GLUT_MULTISAMPLE,
        }.get(name, 0)
    SESSION.init_mode = mode


def glutInitWindowSize(width: Any, height: Any) -> None:
    SESSION.init_size = (
        _int("glutInitWindowSize", "the width", width),
        _int("glutInitWindowSize", "the height", height),
    )


def glutInitWindowPosition(x: Any, y: Any) -> None:
    SESSION.init_position = (
        _int("glutInitWindowPosition", "x", x),
        _int("glutInitWindowPosition", "y", y),
    )


def glutInitContextVersion(major: Any, minor: Any) -> None:
    """Accepted: glemu offers GL 1.x whatever the program asks for."""


def _accept(*args: Any) -> None:
    """Accepted and ignored: nothing to do headless."""


glutInitContextFlags = glutInitContextProfile = _accept


def glutSetOption(what: Any, value: Any) -> None:
    SESSION.options[_int("glutSetOption", "the option", what)] = _int(
        "glutSetOption", "the value", value
    )


# -- windows ---------------------------------------------------------------------------


def glutCreateWindow(title: Any) -> int:
    SESSION.require_init("glutCreateWindow")
    return SESSION.create_window(_text(title))


def glutCreateSubWindow(window: Any, x: Any, y: Any, width: Any, height: Any) -> int:
    """A child window: its own context of its own size (frames of it are its own)."""
    parent = _window("glutCreateSubWindow", window)
    name = "glutCreateSubWindow"
    geometry = tuple(_int(name, "a dimension", v) for v in (x, y, width, height))
    return SESSION.create_window("", parent=parent.id, geometry=geometry)


def glutDestroyWindow(window: Any) -> None:
    SESSION.destroy_window(_window("glutDestroyWindow", window))


def glutSetWindow(window: Any) -> None:
    SESSION.make_current(_window("glutSetWindow", window))


def glutGetWindow() -> int:
    SESSION.require_init("glutGetWindow")
    return SESSION.current.id if SESSION.current is not None else 0


def glutSetWindowTitle(title: Any) -> None:
    window = SESSION.require_window("glutSetWindowTitle")
    window.title = _text(title)
    if SESSION.desktop is not None:
        SESSION.desktop.set_title(window.id, window.title)


def glutSetIconTitle(title: Any) -> None:
    SESSION.require_window("glutSetIconTitle")


def glutPositionWindow(x: Any, y: Any) -> None:
    window = SESSION.require_window("glutPositionWindow")
    x, y = _int("glutPositionWindow", "x", x), _int("glutPositionWindow", "y", y)
    if SESSION.desktop is not None:
        SESSION.desktop.move(window.id, x, y)  # its configure event tells the program
    else:
        window.x, window.y = x, y


def glutReshapeWindow(width: Any, height: Any) -> None:
    """On the desktop, the window is resized and the program's reshape callback told;
    offscreen this is ignored: a window keeps the size it was created with (or
    ``--size``), so that the frames of a run all have one size."""
    window = SESSION.require_window("glutReshapeWindow")
    width = _int("glutReshapeWindow", "the width", width)
    height = _int("glutReshapeWindow", "the height", height)
    if SESSION.desktop is not None:
        SESSION.desktop.resize(window.id, max(1, width), max(1, height))


def _window_call(name: str, act: Callable[[Any, Window], None]) -> Callable[..., None]:
    def call(*args: Any) -> None:
        window = SESSION.require_window(name)
        if SESSION.desktop is not None:
            act(SESSION.desktop, window)

    call.__name__ = call.__qualname__ = name
    call.__doc__ = "Acts on the window on the desktop; offscreen, accepted and ignored."
    return call


def _full_screen(on: bool | None) -> Callable[[Any, Window], None]:
    def act(desktop: Any, window: Window) -> None:
        if window.parent:
            return  # freeglut takes only top-level windows to full screen
        window.full_screen = not window.full_screen if on is None else on
        desktop.full_screen(window.id, window.full_screen)

    return act


glutFullScreen = _window_call("glutFullScreen", _full_screen(True))
glutLeaveFullScreen = _window_call("glutLeaveFullScreen", _full_screen(False))
glutFullScreenToggle = _window_call("glutFullScreenToggle", _full_screen(None))


def _visibility(name: str, state: str) -> Callable[[], None]:
    def call() -> None:
        window = SESSION.require_window(name)
        window.redisplay = state == "normal"  # freeglut posts a display, or takes it back
        if SESSION.desktop is not None:
            SESSION.desktop.set_state(window.id, state)

    call.__name__ = call.__qualname__ = name
    call.__doc__ = (
        "On the desktop, the window shown, hidden or iconified; either way its "
        "display posted or taken back, as freeglut's work list does."
    )
    return call


glutShowWindow = _visibility("glutShowWindow", "normal")
glutHideWindow = _visibility("glutHideWindow", "withdrawn")
glutIconifyWindow = _visibility("glutIconifyWindow", "iconic")
glutPushWindow = _window_call("glutPushWindow", lambda d, w: d.restack(w.id, False))
glutPopWindow = _window_call("glutPopWindow", lambda d, w: d.restack(w.id, True))


def glutWarpPointer(x: Any, y: Any) -> None:
    window = SESSION.require_window("glutWarpPointer")
    x, y = _int("glutWarpPointer", "x", x), _int("glutWarpPointer", "y", y)
    if SESSION.desktop is not None:
        SESSION.desktop.warp_pointer(window.id, x, y)


def glutSetCursor(cursor: Any) -> None:
    window = SESSION.require_window("glutSetCursor")
    window.cursor = _int("glutSetCursor", "the cursor", cursor)
    if SESSION.desktop is not None:
        SESSION.desktop.set_cursor(window.id, window.cursor)


def glutSetWindowData(data: Any) -> None:
    SESSION.require_window("glutSetWindowData").data = data


def glutGetWindowData() -> Any:
    return SESSION.require_window("glutGetWindowData").data


def glutPostRedisplay() -> None:
    SESSION.require_window("glutPostRedisplay").redisplay = True


def glutPostWindowRedisplay(window: Any) -> None:
    _window("glutPostWindowRedisplay", window).redisplay = True


def glutSwapBuffers() -> None:
    """End the frame. freeglut flushes first, so in a single-buffered window this ends the
    frame as glFlush does."""
    window = SESSION.require_window("glutSwapBuffers")
    if window.double_buffered:
        SESSION.end_frame(window)
    else:
        from .. import GL

        GL.glFlush()


# -- callbacks ---------------------------------------------------------------------------


def _window_callback(name: str, key: str) -> Callable[[Any], None]:
    def register(callback: Any) -> None:
        window = SESSION.require_window(name)
        if callback is not None and not callable(callback):
            raise TypeError(f"{name}: the callback must be callable or None, not {callback!r}")
        window.callbacks[key] = callback

    register.__name__ = register.__qualname__ = name
    register.__doc__ = f"Set the current window's {key.replace('_', ' ')} callback (None unsets)."
    return register


WINDOW_CALLBACKS = {
    "glutDisplayFunc": "display",
    "glutReshapeFunc": "reshape",
    "glutKeyboardFunc": "keyboard",
    "glutKeyboardUpFunc": "keyboard_up",
    "glutSpecialFunc": "special",
    "glutSpecialUpFunc": "special_up",
    "glutMouseFunc": "mouse",
    "glutMotionFunc": "motion",
    "glutPassiveMotionFunc": "passive_motion",
    "glutMouseWheelFunc": "mouse_wheel",
    "glutVisibilityFunc": "visibility",
    "glutWindowStatusFunc": "window_status",
    "glutEntryFunc": "entry",
    "glutCloseFunc": "close",
    "glutWMCloseFunc": "close",
    "glutOverlayDisplayFunc": "overlay_display",
    "glutPositionFunc": "position",
    "glutJoystickFunc": "joystick",
    "glutSpaceballMotionFunc": "spaceball_motion",
    "glutSpaceballRotateFunc": "spaceball_rotate",
    "glutSpaceballButtonFunc": "spaceball_button",
    "glutButtonBoxFunc": "button_box",
    "glutDialsFunc": "dials",
    "glutTabletMotionFunc": "tablet_motion",
    "glutTabletButtonFunc": "tablet_button",
}
CALLBACK_SETTERS = {name: _window_callback(name, key) for name, key in WINDOW_CALLBACKS.items()}
_set_window_status = CALLBACK_SETTERS["glutWindowStatusFunc"]
_set_visibility = CALLBACK_SETTERS["glutVisibilityFunc"]


def glutVisibilityFunc(callback: Any) -> None:
    """freeglut's visibility callback is a window status callback that tells visible
    (GLUT_FULLY_RETAINED, GLUT_PARTIALLY_RETAINED) from not: it replaces the window
    status callback, and a later glutWindowStatusFunc replaces it."""
    _set_visibility(callback)
    if callback is None:
        _set_window_status(None)
        return

    def status(state: int) -> None:
        hidden = state in (C.GLUT_HIDDEN, C.GLUT_FULLY_COVERED)
        callback(C.GLUT_NOT_VISIBLE if hidden else C.GLUT_VISIBLE)

    _set_window_status(status)


CALLBACK_SETTERS["glutVisibilityFunc"] = glutVisibilityFunc


def glutIdleFunc(callback: Any) -> None:
    SESSION.require_init("glutIdleFunc")
    SESSION.idle = callback


def glutTimerFunc(msecs: Any, callback: Any, value: Any) -> None:
    """Call ``callback(value)`` once ``msecs`` of program time have passed."""
    SESSION.require_init("glutTimerFunc")
    if not callable(callback):
        raise TypeError(f"glutTimerFunc: the callback must be callable, not {callback!r}")
    due = SESSION.now_ms() + max(0, _int("glutTimerFunc", "the delay", msecs))
    value = _int("glutTimerFunc", "the value", value)
    heapq.heappush(SESSION.timers, (due, next(SESSION.timer_order), callback, value))


def glutMenuStatusFunc(callback: Any) -> None:
    SESSION.require_init("glutMenuStatusFunc")
    SESSION.menu_status = callback


def glutMenuStateFunc(callback: Any) -> None:
    SESSION.require_init("glutMenuStateFunc")
    SESSION.menu_status = None if callback is None else (lambda status, x, y: callback(status))


# -- the main loop -----------------------------------------------------------------------


def glutMainLoop() -> None:
    SESSION.main_loop()


def glutMainLoopEvent() -> None:
    """One pass of the loop, for programs that run their own."""
    SESSION.require_init("glutMainLoopEvent")
    SESSION.loop_event()


def glutLeaveMainLoop() -> None:
    SESSION.require_init("glutLeaveMainLoop")
    SESSION.running = False


# -- queries -----------------------------------------------------------------------------


def glutGet(what: Any) -> int:  # noqa: C901 - one table of queries
    what = _int("glutGet", "the query", what)
    session = SESSION
    if what == C.GLUT_INIT_STATE:
        return int(session.initialized)
    if what == C.GLUT_ELAPSED_TIME:
        return int(session.now_ms()) if session.initialized else 0
    init = {
        C.GLUT_INIT_WINDOW_X: session.init_position[0],
        C.GLUT_INIT_WINDOW_Y: session.init_position[1],
        C.GLUT_INIT_WINDOW_WIDTH: session.init_size[0],
        C.GLUT_INIT_WINDOW_HEIGHT: session.init_size[1],
        C.GLUT_INIT_DISPLAY_MODE: session.init_mode,
        C.GLUT_SCREEN_WIDTH: SCREEN_SIZE[0],
        C.GLUT_SCREEN_HEIGHT: SCREEN_SIZE[1],
        C.GLUT_SCREEN_WIDTH_MM: SCREEN_MM[0],
        C.GLUT_SCREEN_HEIGHT_MM: SCREEN_MM[1],
        C.GLUT_DISPLAY_MODE_POSSIBLE: 1,
        GLUT_VERSION: FREEGLUT_VERSION,
        C.GLUT_ACTION_ON_WINDOW_CLOSE: session.options[C.GLUT_ACTION_ON_WINDOW_CLOSE],
        C.GLUT_MENU_NUM_ITEMS: len(session.current_menu.entries) if session.current_menu else 0,
        C.GLUT_WINDOW_BORDER_WIDTH: 0,
        C.GLUT_WINDOW_HEADER_HEIGHT: 0,
        C.GLUT_DIRECT_RENDERING: 1,
        C.GLUT_FULL_SCREEN: int(session.current.full_screen) if session.current else 0,
        C.GLUT_RENDERING_CONTEXT: C.GLUT_CREATE_NEW_CONTEXT,
    }
    if what in init:
        return int(init[what])
    window = session.current
    if window is None:
        return 0
    mode = window.display_mode
    return int(
        {
            C.GLUT_WINDOW_X: window.x,
            C.GLUT_WINDOW_Y: window.y,
            C.GLUT_WINDOW_WIDTH: window.width,
            C.GLUT_WINDOW_HEIGHT: window.height,
            C.GLUT_WINDOW_BUFFER_SIZE: 32 if mode & C.GLUT_ALPHA else 24,
            C.GLUT_WINDOW_STENCIL_SIZE: 8 if mode & C.GLUT_STENCIL else 0,
            C.GLUT_WINDOW_DEPTH_SIZE: 24 if mode & C.GLUT_DEPTH else 0,
            C.GLUT_WINDOW_RED_SIZE: 8,
            C.GLUT_WINDOW_GREEN_SIZE: 8,
            C.GLUT_WINDOW_BLUE_SIZE: 8,
            C.GLUT_WINDOW_ALPHA_SIZE: 8 if mode & C.GLUT_ALPHA else 0,
            C.GLUT_WINDOW_DOUBLEBUFFER: int(window.double_buffered),
            **dict.fromkeys(
                (
                    C.GLUT_WINDOW_ACCUM_RED_SIZE,
                    C.GLUT_WINDOW_ACCUM_GREEN_SIZE,
                    C.GLUT_WINDOW_ACCUM_BLUE_SIZE,
                    C.GLUT_WINDOW_ACCUM_ALPHA_SIZE,
                ),
                window.context.accum_bits,
            ),
            C.GLUT_WINDOW_RGBA: 1,
            C.GLUT_WINDOW_PARENT: window.parent,
            C.GLUT_WINDOW_NUM_CHILDREN: sum(
                w.parent == window.id for w in session.windows.values()
            ),
            C.GLUT_WINDOW_CURSOR: window.cursor,
            C.GLUT_WINDOW_FORMAT_ID: 0,
        }.get(what, -1)
    )


def glutDeviceGet(what: Any) -> int:
    what = _int("glutDeviceGet", "the query", what)
    window = SESSION.current
    return {
        C.GLUT_HAS_KEYBOARD: 1,
        C.GLUT_HAS_MOUSE: 1,
        C.GLUT_NUM_MOUSE_BUTTONS: 3,
        C.GLUT_DEVICE_KEY_REPEAT: SESSION.key_repeat,
        C.GLUT_DEVICE_IGNORE_KEY_REPEAT: int(window.ignore_key_repeat) if window else 0,
    }.get(what, 0)


def glutLayerGet(what: Any) -> int:
    what = _int("glutLayerGet", "the query", what)
    return {C.GLUT_LAYER_IN_USE: C.GLUT_NORMAL, C.GLUT_TRANSPARENT_INDEX: -1}.get(what, 0)


def glutGetModifiers() -> int:
    """The Shift, Ctrl and Alt keys held at the input event whose callback is running."""
    SESSION.require_init("glutGetModifiers")
    if SESSION.modifiers is None:
        SESSION.warning("glutGetModifiers() called outside an input callback")
        return 0
    return SESSION.modifiers


def glutExtensionSupported(name: Any) -> int:
    from .. import GL

    extensions = GL.glGetString(GL.GL_EXTENSIONS) or b""
    wanted = name.encode() if isinstance(name, str) else bytes(name)
    return int(wanted in extensions.split())


def glutIgnoreKeyRepeat(ignore: Any) -> None:
    """Whether the current window skips auto-repeated keys (scripted keys never repeat)."""
    window = SESSION.require_window("glutIgnoreKeyRepeat")
    window.ignore_key_repeat = bool(_int("glutIgnoreKeyRepeat", "the flag", ignore))


def glutSetKeyRepeat(mode: Any) -> None:
    """Auto-repeated keys on or off for every window (scripted keys never repeat)."""
    SESSION.require_init("glutSetKeyRepeat")
    mode = _int("glutSetKeyRepeat", "the mode", mode)
    if mode not in (C.GLUT_KEY_REPEAT_OFF, C.GLUT_KEY_REPEAT_ON, C.GLUT_KEY_REPEAT_DEFAULT):
        raise GLUTError(f"Invalid glutSetKeyRepeat mode: {mode}")
    off = mode == C.GLUT_KEY_REPEAT_OFF
    SESSION.key_repeat = C.GLUT_KEY_REPEAT_OFF if off else C.GLUT_KEY_REPEAT_ON


def glutReportErrors() -> None:
    """Nothing to report: glemu raises GL errors as PyOpenGL does."""


# -- menus -------------------------------------------------------------------------------


def glutCreateMenu(callback: Any) -> int:
    SESSION.require_init("glutCreateMenu")
    menu = Menu(next(SESSION.menu_ids), callback)
    SESSION.menus[menu.id] = menu
    SESSION.current_menu = menu
    return menu.id


def _menu(name: str) -> Menu:
    SESSION.require_init(name)
    if SESSION.current_menu is None:
        raise GLUTError(f"Function <{name}> called with no current menu defined.")
    return SESSION.current_menu


def glutAddMenuEntry(label: Any, value: Any) -> None:
    menu = _menu("glutAddMenuEntry")
    menu.entries.append((_text(label), _int("glutAddMenuEntry", "the value", value), False))


def glutAddSubMenu(label: Any, submenu: Any) -> None:
    menu = _menu("glutAddSubMenu")
    menu.entries.append((_text(label), _int("glutAddSubMenu", "the menu", submenu), True))


def glutChangeToMenuEntry(item: Any, label: Any, value: Any) -> None:
    menu = _menu("glutChangeToMenuEntry")
    index = _int("glutChangeToMenuEntry", "the item", item) - 1
    if 0 <= index < len(menu.entries):
        menu.entries[index] = (_text(label), _int("glutChangeToMenuEntry", "value", value), False)


def glutChangeToSubMenu(item: Any, label: Any, submenu: Any) -> None:
    menu = _menu("glutChangeToSubMenu")
    index = _int("glutChangeToSubMenu", "the item", item) - 1
    if 0 <= index < len(menu.entries):
        menu.entries[index] = (_text(label), _int("glutChangeToSubMenu", "menu", submenu), True)


def glutRemoveMenuItem(item: Any) -> None:
    menu = _menu("glutRemoveMenuItem")
    index = _int("glutRemoveMenuItem", "the item", item) - 1
    if 0 <= index < len(menu.entries):
        del menu.entries[index]


def glutSetMenu(menu: Any) -> None:
    SESSION.require_init("glutSetMenu")
    SESSION.current_menu = SESSION.menus.get(_int("glutSetMenu", "the menu", menu))


def glutGetMenu() -> int:
    SESSION.require_init("glutGetMenu")
    return SESSION.current_menu.id if SESSION.current_menu else 0


def glutDestroyMenu(menu: Any) -> None:
    SESSION.require_init("glutDestroyMenu")
    removed = SESSION.menus.pop(_int("glutDestroyMenu", "the menu", menu), None)
    if removed is SESSION.current_menu:
        SESSION.current_menu = None


def glutAttachMenu(button: Any) -> None:
    """The current menu opens when ``button`` is pressed in the current window (on the
    desktop: offscreen no pointer opens it). Without a current window or menu, nothing
    (freeglut_return_if_fail)."""
    _attach("glutAttachMenu", button, True)


def glutDetachMenu(button: Any) -> None:
    _attach("glutDetachMenu", button, False)


def _attach(name: str, button: Any, attach: bool) -> None:
    SESSION.require_init(name)
    button = _int(name, "the button", button)
    window, menu = SESSION.current, SESSION.current_menu
    if window is None or menu is None or not 0 <= button < MAX_MENU_BUTTONS:
        return
    if SESSION.active_menu is not None:
        raise GLUTError("Menu manipulation not allowed while menus in use.")
    if attach:
        window.menus[button] = menu.id
    else:
        window.menus.pop(button, None)


def glutSetMenuData(data: Any) -> None:
    _menu("glutSetMenuData")


def glutGetMenuData() -> Any:
    _menu("glutGetMenuData")
    return None
