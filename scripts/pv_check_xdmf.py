"""Open a run's final.xdmf or snapshots.xdmf as ParaView does and say what it holds; optionally
render it.

    xvfb-run -a pvpython scripts/pv_check_xdmf.py DIR/final.xdmf [--png OUT.png]

Prints, for the last time step, each grid's points, cells and arrays (name:components), as
"spheres: points N cells N arrays radius:1 ...". Debian's pvpython needs an X server: run it
under xvfb-run (--force-offscreen-rendering crashes there). docs/paraview.md.
"""
import sys

from paraview.simple import (ExtractBlock, GetActiveViewOrCreate, Render, SaveScreenshot, Show,
                             Xdmf3ReaderS, Xdmf3ReaderT)


def main(argv):
    path = argv[1]
    png = argv[argv.index("--png") + 1] if "--png" in argv else None
    reader = Xdmf3ReaderS(FileName=[path])
    steps = reader.TimestepValues  # a float when the index has one state (final.xdmf)
    times = ([float(steps)] if isinstance(steps, (int, float)) else list(steps)) or [0.0]
    reader.UpdatePipeline(time=times[-1])
    data = reader.GetClientSideObject().GetOutputDataObject(0)
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():  # the leaves: the spheres' grid, the walls' grid
        block = it.GetCurrentDataObject()
        arrays = []
        for attrs in (block.GetPointData(), block.GetCellData()):
            for k in range(attrs.GetNumberOfArrays()):
                a = attrs.GetArray(k)
                arrays.append(f"{a.GetName()}:{a.GetNumberOfComponents()}")
        name = ("spheres" if block.GetPointData().HasArray("radius") else
                "walls" if block.GetCellData().HasArray("wall") else "grid")
        print(f"{name}: points {block.GetNumberOfPoints()} cells {block.GetNumberOfCells()} "
              f"arrays {' '.join(sorted(arrays))}")
        it.GoToNextItem()
    print(f"times {len(times)} last {times[-1]:g}")
    if png:
        view = GetActiveViewOrCreate("RenderView")
        view.ViewTime = times[-1]
        view.OrientationAxesVisibility = 0
        # The "T" reader gives the two grids as blocks Block0, Block1 (the "S" reader merges
        # them into unnamed pieces no filter can pick); which is which is told by their arrays.
        blocks = Xdmf3ReaderT(FileName=[path])
        blocks.UpdatePipeline(time=times[-1])
        tree = blocks.GetClientSideObject().GetOutputDataObject(0)
        first_is_spheres = tree.GetBlock(0).GetPointData().HasArray("radius")
        spheres = ExtractBlock(Input=blocks, Selectors=["/Root/Block0" if first_is_spheres
                                                        else "/Root/Block1"])
        walls = ExtractBlock(Input=blocks, Selectors=["/Root/Block1" if first_is_spheres
                                                      else "/Root/Block0"])
        sd = Show(spheres, view)
        sd.SetRepresentationType("Point Gaussian")
        sd.ScaleByArray = 1
        sd.SetScaleArray = ["POINTS", "radius"]
        sd.UseScaleFunction = 0  # the radius itself, not mapped through a transfer function
        sd.GaussianRadius = 1.0
        sd.ShaderPreset = "Sphere"
        wd = Show(walls, view)
        wd.Opacity = 0.3
        view.CameraPosition = [0.35, -0.45, 0.25]
        view.CameraFocalPoint = [0, 0, 0.03]
        view.CameraViewUp = [0, 0, 1]
        view.ResetCamera()
        Render(view)
        SaveScreenshot(png, view, ImageResolution=[800, 600])
        print(f"wrote {png}")


if __name__ == "__main__":
    main(sys.argv)
