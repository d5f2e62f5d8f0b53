"""LLVM operations that Numba does not offer, for the kernels: fused multiply-add in float32
(llvmpipe evaluates its planes so) and float64 (series in few roundings), and the bits of a
float64 or a float32. Each is one instruction where the CPU has it (LLVM's fma intrinsic
falls back to libm's fma otherwise), inlined, and vectorizes where a libm call would not."""

from __future__ import annotations

from typing import Any

import numba as nb
from llvmlite import ir
from numba.extending import intrinsic


def _fma_of(numba_type: Any, llvm_type: ir.Type) -> Any:
    def fma(typingctx: Any, a: Any, b: Any, c: Any) -> tuple:
        def codegen(context: Any, builder: Any, sig: Any, args: Any) -> Any:
            function = ir.FunctionType(llvm_type, [llvm_type] * 3)
            return builder.call(
                builder.module.declare_intrinsic("llvm.fma", [llvm_type], function), args
            )

        return numba_type(numba_type, numba_type, numba_type), codegen

    return intrinsic(fma)


fma32 = _fma_of(nb.float32, ir.FloatType())
fma32.__doc__ = "fmaf(a, b, c): a x b + c rounded once to float32, as llvmpipe evaluates planes."
fma64 = _fma_of(nb.float64, ir.DoubleType())
fma64.__doc__ = "fma(a, b, c): a x b + c rounded once to float64."


def _bitcast_of(result: Any, argument: Any, llvm_result: ir.Type) -> Any:
    def cast(typingctx: Any, x: Any) -> tuple:
        def codegen(context: Any, builder: Any, sig: Any, args: Any) -> Any:
            return builder.bitcast(args[0], llvm_result)

        return result(argument), codegen

    return intrinsic(cast)


bits_of = _bitcast_of(nb.int64, nb.float64, ir.IntType(64))
bits_of.__doc__ = "A float64's IEEE bits as an int64."
float_of = _bitcast_of(nb.float64, nb.int64, ir.DoubleType())
float_of.__doc__ = "The float64 whose IEEE bits are ``bits``."
# (the sampler reads a float32's exponent and mantissa so)
bits32_of = _bitcast_of(nb.int32, nb.float32, ir.IntType(32))
bits32_of.__doc__ = "A float32's IEEE bits as an int32."
float32_of = _bitcast_of(nb.float32, nb.int32, ir.FloatType())
float32_of.__doc__ = "The float32 whose IEEE bits are ``bits``."
