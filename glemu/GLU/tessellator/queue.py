"""libGLU's event queue and sweep-line dictionary (``libtess/priorityq*.c``, ``dict.c``).

The order in which vertices leave the queue decides the output when several compare equal
under VertLeq, so both structures are libGLU's own: the queue is a sorted array of the
initial vertices (its randomized quicksort with its fixed seed) in front of a binary heap
with free-listed handles for the vertices the sweep adds; the dictionary is a sorted
doubly-linked list searched linearly.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from .mesh import VertLeq

_INIT_SIZE = 32
_MASK64 = (1 << 64) - 1  # C's unsigned long


class _Heap:
    """priorityq-heap.c: nodes[i] holds a handle, handles[h] its key and node."""

    def __init__(self) -> None:
        self.size = 0
        self.max = _INIT_SIZE
        self.node_handle = [0] * (_INIT_SIZE + 1)
        self.handle_key: list[Any] = [None] * (_INIT_SIZE + 1)
        self.handle_node = [0] * (_INIT_SIZE + 1)
        self.initialized = False
        self.free_list = 0
        self.node_handle[1] = 1  # so that minimum() is None

    def _float_down(self, curr: int) -> None:
        n, key, node = self.node_handle, self.handle_key, self.handle_node
        h_curr = n[curr]
        while True:
            child = curr << 1
            if child < self.size and VertLeq(key[n[child + 1]], key[n[child]]):
                child += 1
            h_child = n[child]
            if child > self.size or VertLeq(key[h_curr], key[h_child]):
                n[curr] = h_curr
                node[h_curr] = curr
                return
            n[curr] = h_child
            node[h_child] = curr
            curr = child

    def _float_up(self, curr: int) -> None:
        n, key, node = self.node_handle, self.handle_key, self.handle_node
        h_curr = n[curr]
        while True:
            parent = curr >> 1
            h_parent = n[parent]
            if parent == 0 or VertLeq(key[h_parent], key[h_curr]):
                n[curr] = h_curr
                node[h_curr] = curr
                return
            n[curr] = h_parent
            node[h_parent] = curr
            curr = parent

    def init(self) -> None:
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def insert(self, key_new: Any) -> int:
        self.size += 1
        curr = self.size
        if curr * 2 > self.max:
            grow = self.max
            self.max <<= 1
            self.node_handle += [0] * grow
            self.handle_key += [None] * grow
            self.handle_node += [0] * grow
        if self.free_list == 0:
            free_handle = curr
        else:
            free_handle = self.free_list
            self.free_list = self.handle_node[free_handle]
        self.node_handle[curr] = free_handle
        self.handle_node[free_handle] = curr
        self.handle_key[free_handle] = key_new
        if self.initialized:
            self._float_up(curr)
        return free_handle

    def minimum(self) -> Any:
        return self.handle_key[self.node_handle[1]]

    def is_empty(self) -> bool:
        return self.size == 0

    def extract_min(self) -> Any:
        n, key, node = self.node_handle, self.handle_key, self.handle_node
        h_min = n[1]
        minimum = key[h_min]
        if self.size > 0:
            n[1] = n[self.size]
            node[n[1]] = 1
            key[h_min] = None
            node[h_min] = self.free_list
            self.free_list = h_min
            self.size -= 1
            if self.size > 0:
                self._float_down(1)
        return minimum

    def delete(self, h_curr: int) -> None:
        n, key, node = self.node_handle, self.handle_key, self.handle_node
        curr = node[h_curr]
        n[curr] = n[self.size]
        node[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or VertLeq(key[n[curr >> 1]], key[n[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        key[h_curr] = None
        node[h_curr] = self.free_list
        self.free_list = h_curr


class PriorityQueue:
    """priorityq.c: the vertices inserted before init() sorted once (negative handles),
    those inserted after in the heap (positive handles)."""

    def __init__(self) -> None:
        self.heap = _Heap()
        self.keys: list[Any] = []
        self.order: list[int] = []  # indices into keys, in descending key order
        self.size = 0
        self.initialized = False

    def init(self) -> None:
        keys = self.keys
        order = list(range(self.size))
        leq = lambda i, j: VertLeq(keys[i], keys[j])  # noqa: E731
        seed = 2016473283
        stack = [(0, self.size - 1)]
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & _MASK64
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                i, j = p - 1, r + 1
                while True:
                    i += 1
                    while not leq(order[i], piv):
                        i += 1
                    j -= 1
                    while not leq(piv, order[j]):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if i >= j:
                        break
                order[i], order[j] = order[j], order[i]  # undo the last swap
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):  # insertion sort of the short runs
                piv = order[i]
                j = i
                while j > p and not leq(piv, order[j - 1]):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.order = order
        self.initialized = True
        self.heap.init()

    def insert(self, key_new: Any) -> int:
        if self.initialized:
            return self.heap.insert(key_new)
        curr = self.size
        self.size += 1
        self.keys.append(key_new)
        return -(curr + 1)

    def _sort_top(self) -> Any:
        return self.keys[self.order[self.size - 1]]

    def extract_min(self) -> Any:
        if self.size == 0:
            return self.heap.extract_min()
        sort_min = self._sort_top()
        if not self.heap.is_empty():
            if VertLeq(self.heap.minimum(), sort_min):
                return self.heap.extract_min()
        while True:
            self.size -= 1
            if not (self.size > 0 and self._sort_top() is None):
                break
        return sort_min

    def minimum(self) -> Any:
        if self.size == 0:
            return self.heap.minimum()
        sort_min = self._sort_top()
        if not self.heap.is_empty():
            heap_min = self.heap.minimum()
            if VertLeq(heap_min, sort_min):
                return heap_min
        return sort_min

    def delete(self, curr: int) -> None:
        if curr >= 0:
            self.heap.delete(curr)
            return
        self.keys[-(curr + 1)] = None
        while self.size > 0 and self._sort_top() is None:
            self.size -= 1


class DictNode:
    __slots__ = ("key", "next", "prev")

    def __init__(self, key: Any) -> None:
        self.key = key
        self.next: DictNode = self
        self.prev: DictNode = self


class Dictionary:
    """dict.c: a sorted list under ``leq(key1, key2)``, ``head`` its dummy node."""

    def __init__(self, leq: Callable[[Any, Any], bool]) -> None:
        self.head = DictNode(None)
        self.leq = leq

    def insert_before(self, node: DictNode, key: Any) -> DictNode:
        while True:
            node = node.prev
            if node.key is None or self.leq(node.key, key):
                break
        new = DictNode(key)
        new.next = node.next
        node.next.prev = new
        new.prev = node
        node.next = new
        return new

    def insert(self, key: Any) -> DictNode:
        return self.insert_before(self.head, key)

    @staticmethod
    def delete(node: DictNode) -> None:
        node.next.prev = node.prev
        node.prev.next = node.next

    def search(self, key: Any) -> DictNode:
        node = self.head
        while True:
            node = node.next
            if node.key is None or self.leq(key, node.key):
                return node
