"""A minimal PNG encoder for the GL pictures: 8-bit RGB, no filtering, fast deflate.

Mostly-white pictures compress well without PNG's row filters, and the encoder
is several times faster than Pillow's adaptive filtering; pdfTeX copies the
compressed data into the PDF as it is.  The deflate is zlib-ng's (``zlib_ng``),
whose level 1 is 2.7× faster than zlib's on the class's 72 pictures (0.047 s against
0.127 s) for 17 % more bytes.  Not ISA-L's, though faster still: in two runs of the
class it gave one picture (the same pixels) different, valid bytes, and running twice
must give the same files.  Pure: an array in, bytes out.
"""
from __future__ import annotations

import struct
import zlib

import numpy as np
from zlib_ng import zlib_ng

SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _chunk(kind: bytes, data: bytes) -> bytes:
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def png_bytes(rgb: np.ndarray, level: int = 1) -> bytes:
    """The PNG file of an ``height × width × 3`` uint8 array, top row first."""
    height, width, channels = rgb.shape
    if channels != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"expected height × width × 3 uint8, got {rgb.shape} {rgb.dtype}")
    rows = np.empty((height, 1 + 3 * width), dtype=np.uint8)
    rows[:, 0] = 0  # filter type 0 (None) for every row
    rows[:, 1:].reshape(height, width, 3)[...] = rgb  # a view of rows: one copy, not two
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8 bit, RGB, no interlace
    return (SIGNATURE + _chunk(b"IHDR", header)
            + _chunk(b"IDAT", zlib_ng.compress(rows, level)) + _chunk(b"IEND", b""))
