"""Mesa's conversions between component kinds (``src/util/format/format_utils.h``) and the
route ``_mesa_format_convert`` (``src/mesa/main/format_utils.c``) takes through them.

Values travel as numpy arrays: int64 for the integer kinds (unorm codes included), float32
for ``"f32"``. A conversion between two array kinds is direct (``_mesa_swizzle_and_convert``);
one from or to a packed kind goes through an 8-bit or a float intermediate (``route``), so
that, for example, a GL_SHORT value stored into 4 bits is rounded twice.
"""

from __future__ import annotations

from itertools import pairwise

import numpy as np

Kind = str | tuple


def _max(bits: int) -> int:
    return (1 << bits) - 1


def kind_bits(kind: Kind) -> int:
    """The bits of a kind's values."""
    return kind[1] if isinstance(kind, tuple) else int(kind[1:])


def _unsigned(kind: Kind) -> bool:
    return isinstance(kind, tuple) or kind[0] == "u"


def _extend(x: np.ndarray, src: int, dst: int) -> np.ndarray:
    """EXTEND_NORMALIZED_INT: a code widened by bit replication."""
    out = x * (_max(dst) // _max(src))
    if dst % src:
        out = out + (x >> (src - dst % src))
    return out


def unorm_to_unorm(x: np.ndarray, src: int, dst: int) -> np.ndarray:
    """_mesa_unorm_to_unorm: widened by replication, narrowed with rounding."""
    if src < dst:
        return _extend(x, src, dst)
    if src > dst:
        return (x * _max(dst) + ((1 << (src - 1)) - 1)) // _max(src)
    return x


def _float_to_norm(x: np.ndarray, bits: int, signed: bool) -> np.ndarray:
    """_mesa_float_to_unorm / _mesa_float_to_snorm: clamped, x * max in float32 rounded half
    to even (NaN read as 0)."""
    x = np.asarray(x, np.float32)
    top = np.int64(_max(bits - 1 if signed else bits))
    with np.errstate(invalid="ignore", over="ignore"):  # huge values: clamped just below
        scaled = np.nan_to_num(np.rint(x * np.float32(top)), nan=0.0, posinf=0.0, neginf=0.0)
    # In integers: the limits of 32 bits are not float32 numbers (x > 1 gives 2^32 - 1).
    low = -top if signed else np.int64(0)
    # (clipped into int64 only: what lies outside [-1, 1] is replaced below; 1 itself may
    # scale past top, as Mesa's does)
    inside = np.clip(scaled, -(2.0**62), 2.0**62).astype(np.int64)
    return np.where(x > 1, top, np.where(x < (-1 if signed else 0), low, inside))


def clamped_float_to_unorm(x: np.ndarray, bits: int) -> np.ndarray:
    """llvmpipe's lp_build_clamped_float_to_unsigned_norm for floats in [0, 1] and up to 23
    bits: the low ``bits`` bits of x * ((2^bits - 1) / 2^bits) + 2^(23 - bits) in float32
    (each rounded to even)."""
    scale = np.float32(_max(bits) / (1 << bits))
    biased = np.asarray(x, np.float32) * scale + np.float32(1 << (23 - bits))
    return (biased.astype(np.float32).view(np.uint32) & _max(bits)).astype(np.int64)


def float_to_ubyte(x: np.ndarray) -> np.ndarray:
    """util's float_to_ubyte (``u_math.h``): 0 below 0 (and NaN), 255 from 1, else the low
    byte of the bits of x * (255 / 256) + 32768 in float32."""
    x = np.asarray(x, np.float32)
    with np.errstate(invalid="ignore"):
        inside = np.where((x > 0) & (x < 1), x, np.float32(0))
        return np.where(~(x > 0), 0, np.where(x >= 1, 255, clamped_float_to_unorm(inside, 8)))


def _float_to_field(x: np.ndarray, bits: int) -> np.ndarray:
    """A unorm channel from float as util_format's generated pack functions compute it (a
    packed format's field, or any channel packed from RGBA float): 8 bits by
    ``float_to_ubyte``, others util_iround(clamp(x) * max), which on x86-64 is
    (int)(f + 0.5f), so halves round up (NaN gives 0)."""
    if bits == 8:
        return float_to_ubyte(x)
    x = np.nan_to_num(np.asarray(x, np.float32), nan=0.0)
    clamped = np.clip(x, np.float32(0), np.float32(1))
    return np.trunc(clamped * np.float32(_max(bits)) + np.float32(0.5)).astype(np.int64)


def unorm_scale(bits: int) -> np.float32:
    """What a ``bits``-bit unorm code is multiplied by to make its float: 1 / (2^bits - 1)
    in float32."""
    return np.float32(1) / np.float32(_max(bits))


def _scale_bits(x: np.ndarray, src: int, dst: int) -> np.ndarray:
    """llvmpipe's scale_bits (``lp_state_fs.c``): ``src``-bit blend values into a packed
    storage's ``dst``-bit field. Into 4 bits through float (x / (2^src - 1) rounded by
    ``clamped_float_to_unorm``); into a field no narrower than the bits dropped, by a shift
    (truncated: 8 into 5, 6 or 3 of 5-5-5-1 and 5-6-5; 16 into 10); else as
    ((x >> dst) * (2^dst - 1) + 2^(dropped - 1)) >> dropped (8 into 3 and 2, 16 into 2)."""
    dropped = src - dst
    if dropped <= 0:
        return x
    if dropped <= dst:
        if dst == 4:
            return clamped_float_to_unorm(to_float(x, ("unorm", src)), dst)
        return x >> dropped
    return ((x >> dst) * ((1 << dst) - 1) + (1 << (dropped - 1))) >> dropped


def render_target_codes(colors: np.ndarray, kinds: tuple) -> np.ndarray:
    """Fragment colors (..., channels), one a storage channel of ``kinds``, as llvmpipe
    writes them into a render target of that storage (a blit: GL_GENERATE_MIPMAP's levels,
    glCopyTexImage): into its blend type, 8 bits for a storage of at most 8 bits a channel
    (``colors`` then 8-bit codes, the 8-bit sampler's), else 16 (``colors`` floats,
    ``clamped_float_to_unorm``), then each channel into its bits (``_scale_bits``).
    int64 codes."""
    blend_bits = 8 if max(kind_bits(k) for k in kinds) <= 8 else 16
    if blend_bits == 16:
        colors = clamped_float_to_unorm(colors, blend_bits)
    codes = [_scale_bits(colors[..., j], blend_bits, kind_bits(k)) for j, k in enumerate(kinds)]
    return np.stack(codes, axis=-1).astype(np.int64)


def to_float(x: np.ndarray, kind: Kind) -> np.ndarray:
    """_mesa_unorm_to_float / _mesa_snorm_to_float: x * (1 / max) in float32."""
    if kind == "f32":
        return np.asarray(x, np.float32)
    if _unsigned(kind):
        return x.astype(np.float32) * unorm_scale(kind_bits(kind))
    top = _max(kind_bits(kind) - 1)
    scaled = x.astype(np.float32) * (np.float32(1) / np.float32(top))
    return np.where(x <= -top, np.float32(-1), scaled).astype(np.float32)


def direct(x: np.ndarray, src: Kind, dst: Kind) -> np.ndarray:
    """Values converted from ``src`` to ``dst`` as ``_mesa_swizzle_and_convert`` (or a packed
    format's pack and unpack functions) converts them. From signed to signed is not needed
    (textures are unsigned) and not done."""
    if src == dst:
        return x
    if dst == "f32":
        return to_float(x, src)
    bits = kind_bits(dst) if _unsigned(dst) else kind_bits(dst) - 1
    if src == "f32":
        if isinstance(dst, tuple):
            return _float_to_field(x, kind_bits(dst))
        return _float_to_norm(x, kind_bits(dst), not _unsigned(dst)).astype(np.int64)
    if _unsigned(src):
        return unorm_to_unorm(x, kind_bits(src), bits)
    assert _unsigned(dst), (src, dst)
    positive = unorm_to_unorm(np.maximum(x, 0), kind_bits(src) - 1, bits)
    return np.where(x < 0, 0, positive)  # _mesa_snorm_to_unorm


def route(
    src: Kind, dst: Kind, dst_bits: int, rgba_source: bool = False, into_storage: bool = False
) -> tuple:
    """The kinds a value passes through from ``src`` to ``dst`` in ``_mesa_format_convert``,
    ``dst_bits`` being the destination's widest channel: directly between array kinds, and
    into any storage from RGBA float or 8-bit data (``rgba_source``: its
    ``_mesa_pack_float_rgba_row`` and ``_mesa_pack_ubyte_rgba_row`` shortcuts, so 8 bits
    go into 10 by replication, and float is rounded as util_format packs it); otherwise
    through float for a signed or float destination or one wider than 8 bits, else through
    8 bits. Into a texture's storage (``into_storage``: texstore passes it as a mesa_format,
    never as an array format) float is packed by ``_mesa_pack_float_rgba_row``, so a packed
    type's 10-bit 820 goes into 16 bits as 52531 (util_iround of 52530.5), where the same
    float read back into GL_UNSIGNED_SHORT (``_mesa_swizzle_and_convert``) gives 52530."""
    if rgba_source and src == "f32" and isinstance(dst, str) and _unsigned(dst):
        if kind_bits(dst) <= 16:  # _mesa_pack_float_rgba_row's rounding (_float_to_field)
            return (src, ("unorm", kind_bits(dst)))
    if (isinstance(src, str) and isinstance(dst, str)) or rgba_source:
        return (src, dst)
    middle = "f32" if not _unsigned(dst) or dst_bits > 8 else "u8"
    if into_storage and middle == "f32" and isinstance(dst, str):
        return (src, middle, ("unorm", kind_bits(dst)))  # (storages are unsigned)
    return (src, middle, dst)


def run(x: np.ndarray, kinds: tuple) -> np.ndarray:
    """``x`` converted along ``kinds`` (a ``route``)."""
    for a, b in pairwise(kinds):
        x = direct(x, a, b)
    return x


def one(kind: Kind) -> np.ndarray:
    """The value 1.0 of a kind (Mesa's swizzle ONE)."""
    if kind == "f32":
        return np.float32(1)
    return np.int64(_max(kind_bits(kind) if _unsigned(kind) else kind_bits(kind) - 1))


def numpy_type(kind: str) -> np.dtype:
    """The numpy type of an array kind."""
    if kind == "f32":
        return np.dtype(np.float32)
    return np.dtype(f"{'u' if kind[0] == 'u' else ''}int{kind[1:]}")


def unorm8_to_type(u8: np.ndarray, kind: str) -> np.ndarray:
    """8-bit color channels in the numpy type of an array kind, as Mesa's packing writes them:
    wider unsigned types repeat the byte, signed ones halve it, floats are u * (1/255)."""
    return direct(u8.astype(np.int64), "u8", kind).astype(numpy_type(kind))
