"""pipetool: automatic 3D layout of building pipes, after Yang, Zheng and Lin's DRL pipe-layout paper."""

__version__ = "0.1.0"
