"""ptvk from Python: Projected Tetrahedra volume rendering on Vulkan.

numpy in, numpy out::

    import ptvk
    r = ptvk.Renderer("scenes/default.json")
    img = r.render()                  # img.rgba: (H, W, 4) float32, linear premultiplied
    img.save("default.png")           # sRGB over the scene background

See the README's "Python" section for the whole API.
"""
from ._image import Image, read_exr
from ._mesh import Mesh
from ._metrics import diff, false_colour, load_bench
from ._render import Renderer, look_at
from ._tf import TransferFunction, srgb_to_linear

__all__ = ["Image", "Mesh", "Renderer", "TransferFunction", "diff", "false_colour", "load_bench", "look_at",
           "read_exr", "srgb_to_linear"]
__version__ = "0.1.0"
