"""Window events delivered to a program's callbacks as freeglut 3.4 on X11 delivers them
(``fgPlatformProcessSingleEvent`` in fg_main_x11.c, menus as fg_menu.c opens and closes
them); the events come from :mod:`._desktop`."""

from __future__ import annotations

import locale
from typing import Any

from . import constants as C
from ._desktop import InputEvent

# The functions take the session (glemu.GLUT._session.Session, which calls them) and its
# Window records; typed Any, since that module imports this one.
Session = Window = Any

# freeglut_ext.h's codes (PyOpenGL's GLUT_KEY_NUM_LOCK, _BEGIN and _DELETE say 6: freeglut
# passes these)
KEY_NUM_LOCK, KEY_BEGIN, KEY_DELETE = 0x6D, 0x6E, 0x6F
KEY_SHIFT_L, KEY_SHIFT_R, KEY_CTRL_L, KEY_CTRL_R = 0x70, 0x71, 0x72, 0x73
KEY_ALT_L, KEY_ALT_R, KEY_SUPER_L, KEY_SUPER_R = 0x74, 0x75, 0x76, 0x77
ACTIVE_SUPER = 0x8

# The keys without text, by X keysym name, as freeglut's switch maps them to GLUT_KEY_*
# (Prior and Page_Up are one keysym, which Tk may name either way).
SPECIAL_KEYSYMS = {
    **{f"F{n}": n for n in range(1, 13)},
    **dict.fromkeys(("Left", "KP_Left"), C.GLUT_KEY_LEFT),
    **dict.fromkeys(("Right", "KP_Right"), C.GLUT_KEY_RIGHT),
    **dict.fromkeys(("Up", "KP_Up"), C.GLUT_KEY_UP),
    **dict.fromkeys(("Down", "KP_Down"), C.GLUT_KEY_DOWN),
    **dict.fromkeys(("Prior", "Page_Up", "KP_Prior", "KP_Page_Up"), C.GLUT_KEY_PAGE_UP),
    **dict.fromkeys(("Next", "Page_Down", "KP_Next", "KP_Page_Down"), C.GLUT_KEY_PAGE_DOWN),
    **dict.fromkeys(("Home", "KP_Home"), C.GLUT_KEY_HOME),
    **dict.fromkeys(("End", "KP_End"), C.GLUT_KEY_END),
    **dict.fromkeys(("Insert", "KP_Insert"), C.GLUT_KEY_INSERT),
    "Num_Lock": KEY_NUM_LOCK,
    "KP_Begin": KEY_BEGIN,
    "KP_Delete": KEY_DELETE,
    "Shift_L": KEY_SHIFT_L,
    "Shift_R": KEY_SHIFT_R,
    "Control_L": KEY_CTRL_L,
    "Control_R": KEY_CTRL_R,
    "Alt_L": KEY_ALT_L,
    "Alt_R": KEY_ALT_R,
    **dict.fromkeys(("Meta_L", "Super_L"), KEY_SUPER_L),
    **dict.fromkeys(("Meta_R", "Super_R"), KEY_SUPER_R),
}

REPEAT_WAIT_MS = 5  # how long an auto-repeated release's press may take to come after it
SHIFT, LOCK, CONTROL, MOD1, MOD2 = 0x1, 0x2, 0x4, 0x8, 0x10  # X's modifier masks
BUTTON_MASKS = 0x100 | 0x200 | 0x400 | 0x800 | 0x1000  # Button1Mask .. Button5Mask


def modifiers(state: int) -> int:
    """glutGetModifiers' value for an X event's state (fgPlatformGetModifiers: Lock counts
    as Shift, and Mod2, usually Num Lock, as GLUT_ACTIVE_SUPER)."""
    active = 0
    if state & (SHIFT | LOCK):
        active |= C.GLUT_ACTIVE_SHIFT
    if state & CONTROL:
        active |= C.GLUT_ACTIVE_CTRL
    if state & MOD1:
        active |= C.GLUT_ACTIVE_ALT
    if state & MOD2:
        active |= ACTIVE_SUPER
    return active


def deliver(session: Session, event: InputEvent) -> None:
    """One event to the callbacks of its window (none if the window is gone)."""
    window = session.windows.get(event.window)
    if window is None:
        return
    kind = event.kind
    if kind in ("key", "key_up"):
        _key(session, window, event)
    elif kind in ("press", "release"):
        window.pointer = (event.x, event.y)
        _button(session, window, event)
    elif kind == "motion":
        window.pointer = (event.x, event.y)
        if session.active_menu is None:
            name = "motion" if event.state & BUTTON_MASKS else "passive_motion"
            session.call_with_modifiers(window, name, modifiers(event.state), event.x, event.y)
    elif kind in ("enter", "leave"):
        window.pointer = (event.x, event.y)
        session.call(window, "entry", C.GLUT_ENTERED if kind == "enter" else C.GLUT_LEFT)
    elif kind == "configure":
        session.configured(window, event.x, event.y, event.width, event.height)
    elif kind == "status":
        window.visible = event.value not in (C.GLUT_HIDDEN, C.GLUT_FULLY_COVERED)
        session.call(window, "window_status", event.value)
    elif kind == "close":
        session.close_window(window)
    elif kind == "menu_closed":
        if session.active_menu is not None and session.active_menu[0] is window:
            session.menu_closed()
    elif kind == "menu":
        session.menu_chosen(window, event.button, event.value)


def _key(session: Session, window: Window, event: InputEvent) -> None:
    press = event.kind == "key"
    if session.key_repeat == C.GLUT_KEY_REPEAT_OFF or window.ignore_key_repeat:
        if not press:
            # freeglut asks X whether the key is still down; an auto-repeated release is
            # followed at once by its press, at the same time
            after = session.desktop.next_event(REPEAT_WAIT_MS)
            window.key_repeating = (
                after is not None
                and after.kind == "key"
                and after.keycode == event.keycode
                and after.time == event.time
            )
    else:
        window.key_repeating = False
    if window.key_repeating:
        if press:
            window.key_repeating = False
        return
    keyboard, special = ("keyboard", "special") if press else ("keyboard_up", "special_up")
    if window.callbacks.get(keyboard) is None and window.callbacks.get(special) is None:
        return
    active = modifiers(event.state)
    text = event.char if press else window.key_texts.get(event.keycode, "")
    if press:
        window.key_texts[event.keycode] = event.char
    byte = looked_up(event.symbol, event.state, text)
    if byte is not None:
        session.call_with_modifiers(window, keyboard, active, byte, event.x, event.y)
        return
    code = SPECIAL_KEYSYMS.get(event.keysym)
    if code is not None:
        session.call_with_modifiers(window, special, active, code, event.x, event.y)


# The keysyms below Latin-1's with text: their low 7 bits (Xlib's _XTranslateKeySym)
ASCII_KEYSYMS = {
    *range(0xFF08, 0xFF0C),  # BackSpace, Tab, Linefeed, Clear
    0xFF0D,  # Return
    0xFF1B,  # Escape
    0xFF80,  # KP_Space
    0xFF89,  # KP_Tab
    0xFF8D,  # KP_Enter
    *range(0xFFAA, 0xFFBA),  # KP_Multiply .. KP_9
    0xFFBD,  # KP_Equal
    0xFFFF,  # Delete
}


def looked_up(symbol: int, state: int, fallback: str) -> bytes | None:
    """The first byte of the text XLookupString gives for a key (what freeglut passes to
    the keyboard callbacks), None for a key without text (a special key). Text outside
    ASCII is in the locale's encoding, as Xlib gives it (UTF-8 under Python's C.UTF-8:
    its first byte); ``fallback`` is Tk's text for a keysym this does not know."""
    if symbol in ASCII_KEYSYMS:
        text = chr(0x20 if symbol == 0xFF80 else symbol & 0x7F)
    elif symbol == 0xAD:  # hyphen
        text = "-"
    elif 0x20 <= symbol <= 0x7E or 0xA0 <= symbol <= 0xFF:
        text = chr(symbol)
    elif 0x01000000 <= symbol <= 0x0110FFFF:
        text = chr(symbol - 0x01000000)
    else:
        text = fallback[:1]
    if not text:
        return None
    try:
        encoded = text.encode(locale.getpreferredencoding(False))
    except (UnicodeEncodeError, LookupError):
        return None
    code = encoded[0]
    if state & CONTROL and len(encoded) == 1:  # Xlib's control characters
        if 0x40 <= code < 0x7F or code == 0x20:
            code &= 0x1F
        elif code == 0x32:  # 2
            code = 0
        elif 0x33 <= code <= 0x37:  # 3 .. 7
            code -= 0x33 - 0x1B
        elif code == 0x38:  # 8
            code = 0x7F
        elif code == 0x2F:  # /
            code = 0x1F
    return bytes([code])


def _button(session: Session, window: Window, event: InputEvent) -> None:
    button = event.button - 1  # X numbers its buttons from 1, GLUT from 0
    pressed = event.kind == "press"
    if session.check_menu(window, button, pressed, event.x, event.y):
        return
    mouse = window.callbacks.get("mouse")
    wheel = window.callbacks.get("mouse_wheel")
    if mouse is None and wheel is None:
        return
    active = modifiers(event.state)
    if button < 3 or button > 4 or wheel is None:
        state = C.GLUT_DOWN if pressed else C.GLUT_UP
        session.call_with_modifiers(window, "mouse", active, button, state, event.x, event.y)
    elif pressed:
        direction = 1 if button & 1 else -1  # X's button 4 turns the wheel up
        session.call_with_modifiers(window, "mouse_wheel", active, 0, direction, event.x, event.y)
