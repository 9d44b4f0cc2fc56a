"""Reads spall's particle output (particles_NNNNN.pvtu and its .vtu pieces, binary
base64 with UInt32 headers, as io/vtu_writer.cc writes them) into numpy arrays, for the
plot scripts of the examples. Not a general VTK reader.

    import spall_vtu
    frame = spall_vtu.last_frame(OUTPUT_DIR)            # path of the last particles .pvtu
    points, fields = spall_vtu.read_particles(frame)    # (n, 3) array, {name: array}
"""
import base64
import glob
import os
import struct
import xml.etree.ElementTree as ElementTree

import numpy

TYPES = {"Float64": numpy.float64, "Float32": numpy.float32, "Int32": numpy.int32, "UInt32": numpy.uint32,
         "Int64": numpy.int64, "UInt64": numpy.uint64, "UInt8": numpy.uint8, "Int8": numpy.int8}


def decode(array):
    """The values of one binary <DataArray>, shaped (n, components)."""
    raw = base64.b64decode("".join(array.text.split()))
    (n_bytes,) = struct.unpack("<I", raw[:4])
    values = numpy.frombuffer(raw[4:4 + n_bytes], dtype=TYPES[array.get("type")])
    return values.reshape(-1, int(array.get("NumberOfComponents", "1")))


def read_piece(path):
    piece = ElementTree.parse(path).getroot().find("UnstructuredGrid/Piece")
    points = decode(piece.find("Points/DataArray"))
    fields = {a.get("Name"): decode(a) for a in piece.findall("PointData/DataArray")}
    return points, fields


def read_particles(pvtu):
    """Points and point fields of all the pieces of a .pvtu, concatenated."""
    root = ElementTree.parse(pvtu).getroot()
    folder = os.path.dirname(pvtu)
    pieces = [read_piece(os.path.join(folder, p.get("Source"))) for p in root.iter("Piece")]
    points = numpy.concatenate([p for p, _ in pieces])
    names = pieces[0][1].keys()
    return points, {n: numpy.concatenate([f[n] for _, f in pieces]) for n in names}


def last_frame(directory, prefix="particles"):
    frames = sorted(glob.glob(os.path.join(directory, prefix + "_*.pvtu")))
    if not frames:
        raise SystemExit("no " + prefix + "_*.pvtu in " + directory + " (set Output/Frame interval)")
    return frames[-1]
