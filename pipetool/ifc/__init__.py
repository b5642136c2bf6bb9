"""IFC in and out: a storey of a model as a scene (storey), and routed pipes back as IFC pipe segments and
fittings: pieces placed along each route (pieces), written into a new model or a copy of the imported one
(write), and read back from the file alone (readback)."""

from __future__ import annotations

from .model import MAX_IFC_BYTES, open_model
from .pieces import BEND_RADIUS, MIN_BEND_RADIUS, Piece, pipe_pieces
from .readback import read_back
from .storey import (DEFAULT_CLASSES, IMPORT_SUPPORTS, MAX_COORD_M, MAX_HEIGHT_M, ImportSummary, StoreyInfo,
                     check_classes, find_storey, import_storey, list_storeys, load_ports, model_storeys,
                     parse_pipe_arg)
from .write import ExportSummary, export_ifc

__all__ = ["BEND_RADIUS", "DEFAULT_CLASSES", "IMPORT_SUPPORTS", "MAX_COORD_M", "MAX_HEIGHT_M", "MAX_IFC_BYTES",
           "MIN_BEND_RADIUS", "ExportSummary", "ImportSummary", "Piece", "StoreyInfo", "check_classes",
           "export_ifc", "find_storey", "import_storey", "list_storeys", "load_ports", "model_storeys", "open_model",
           "parse_pipe_arg", "pipe_pieces", "read_back"]
