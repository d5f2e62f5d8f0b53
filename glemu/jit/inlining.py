"""Compiled functions that LLVM inlines into the kernels calling them: ``inlined_by_llvm``.

A function called by many kernel variants (the texture's rows) is compiled once, cached, and
its optimized code linked into each caller's module, where Numba's calling convention would
pass each array argument as its fields: a textured row's call passed some 135 values, and
copying them took a quarter of a textured mesh's frame. Numba's own ``inline="always"``
inlines untyped IR and types each copy again (minutes for a textured variant); LLVM's
``alwaysinline`` on the linked copy makes the caller's module optimization inline it, at the
cost of optimizing the inlined code in each caller (what linking already cost).

Numba has no option for it: its code library's ``_get_module_for_linking`` (which gives the
copy a caller links in, the same for a function loaded from the cache) is wrapped here.
"""

from __future__ import annotations

import weakref
from typing import Any

from numba.core import codegen

_marked: weakref.WeakSet = weakref.WeakSet()  # the dispatchers whose code is inlined
_module_for_linking = codegen.CPUCodeLibrary._get_module_for_linking


def inlined_by_llvm(dispatcher: Any) -> Any:
    """Mark ``dispatcher`` (a Numba dispatcher) so that every compiled function calling it
    inlines its code; returns it."""
    _marked.add(dispatcher)
    return dispatcher


def _linked_inline(library: Any) -> Any:
    module = _module_for_linking(library)
    for dispatcher in _marked:
        for result in dispatcher.overloads.values():
            if result.library is library:
                function = module.get_function(result.fndesc.llvm_func_name)
                function.add_function_attribute("alwaysinline")  # (idempotent)
    return module


codegen.CPUCodeLibrary._get_module_for_linking = _linked_inline
