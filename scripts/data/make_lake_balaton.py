#!/usr/bin/python3
"""Makes the shoreline and the synthetic bed of xml_cases/lake_balaton.xml:

    scripts/data/make_lake_balaton.py [OUT_FOLDER]      (default: xml_cases/data)

writes, in OUT_FOLDER, lake_balaton_gshhg.geojson (the shoreline as the database gives it),
lake_balaton_shore.geojson (the same, its corners rounded: the case's shore) and
lake_balaton_bed.tif, all in EPSG:23700 (HD72 / EOV, the Hungarian national grid, metres; x east,
y north). Their output is committed, so that running a case needs neither GMT nor its database.

Shoreline. Lake Balaton's shore from the GSHHG database (Wessel & Smith 1996; version 2.3.7,
full resolution), which Debian packages for GMT (gmt, gmt-gshhg-full):
    gmt coast -R17.1/18.3/46.6/47.2 -Df -M -W -A0/2/2
prints the level-2 (lake) shore segments in the region, cut where the database's bins cut it;
    gmt connect -T1e-6
joins the segments whose ends coincide into one closed ring (480 vertices, counter-clockwise).
The ring is reprojected vertex by vertex from WGS 84 (EPSG:4326) with OGR and written as one
Polygon feature (lake_balaton_gshhg.geojson). Its vertices are 390 m apart on average and it
turns by up to 60 degrees at one vertex; mirror walls need a shore that is smooth over a kernel
radius (R0 = 320 m at dx = 100 m; docs/real-lakes.md, "Your own lake"), so the case's shore
(lake_balaton_shore.geojson) is the ring after CHAIKIN_PASSES passes of Chaikin's corner cutting
(Chaikin 1974: each edge is replaced by its points at 1/4 and 3/4, which converges to a
quadratic B-spline through the edges' midpoints): 3840 vertices, none turning by more than
9 degrees, the area 0.03 km^2 smaller. GDAL's GeoJSON driver writes the CRS as the `crs` member of GeoJSON's 2008
draft (RFC 7946 dropped it and allows only WGS 84 degrees); GDAL, and so Seiche, reads it back.

Bed. No public bathymetry raster of Balaton is at hand, so the bed is SYNTHETIC: a depth that
depends only on the distance s from the shore,
    d(s) = D_SHORE + (D_DEEP - D_SHORE) (1 - exp(-s / SHELF)),
1 m at the shore (the lake model has solid walls and no wetting and drying, and its wind term
divides by the depth), D_DEEP chosen so that the lake's mean depth is 3.2 m (the surveyed mean
is about 3.2 m). The real lake is deepest (about 11 m) in the narrow Tihany strait, where this
bed is shallow: the synthetic bed has the lake's size and mean depth, not its basins. z = -d on
CELL-metre cells; a cell whose centre lies outside the water within 1.5 cells of the shore
holds z = -D_SHORE, so that a point in the water always has valid cells around it (bilinear
sampling, docs/real-lakes.md); every other cell is no-data (-9999). To use a surveyed raster,
see docs/real-lakes.md, "Lake Balaton".

Installs what it needs with apt-get when missing: gmt, gmt-gshhg-full, python3-gdal, python3-numpy."""
import math
import os
import shutil
import subprocess
import sys
import tempfile


def apt_install(*packages):
    subprocess.check_call(["apt-get", "install", "-y", *packages])


try:
    import numpy as np
    from osgeo import gdal, ogr, osr
except ImportError:
    apt_install("python3-gdal", "python3-numpy")
    import numpy as np
    from osgeo import gdal, ogr, osr

EPSG = 23700
REGION = "17.1/18.3/46.6/47.2"   # lon_min/lon_max/lat_min/lat_max, degrees
D_SHORE, SHELF, MEAN_DEPTH = 1.0, 700.0, 3.2   # m, m, m
CELL, NO_DATA = 50.0, -9999.0
CHAIKIN_PASSES = 3
GSHHG_FILE = "/usr/share/gmt-gshhg/binned_GSHHS_f.nc"


def gmt_ring():
    """The lake's shore as (lon, lat) pairs, one closed ring without the repeated vertex."""
    if shutil.which("gmt") is None or not os.path.exists(GSHHG_FILE):
        apt_install("gmt", "gmt-gshhg-full")
    with tempfile.TemporaryDirectory() as scratch:  # GMT leaves a gmt.history where it runs
        segments = subprocess.run(["gmt", "coast", "-R" + REGION, "-Df", "-M", "-W", "-A0/2/2"],
                                  check=True, capture_output=True, text=True, cwd=scratch).stdout
        joined = subprocess.run(["gmt", "connect", "-T1e-6"], input=segments, check=True,
                                capture_output=True, text=True, cwd=scratch).stdout
    rings, ring = [], []
    for line in joined.splitlines():
        if line.startswith(">"):
            if ring:
                rings.append(ring)
            ring = []
        elif line.strip():
            ring.append(tuple(float(value) for value in line.split()[:2]))
    if ring:
        rings.append(ring)
    if len(rings) != 1 or rings[0][0] != rings[0][-1]:
        sys.exit("make_lake_balaton: gmt connect gave %d segment(s), not one closed ring" %
                 len(rings))
    return rings[0][:-1]


def chaikin(ring):
    """One pass of corner cutting over a closed ring: each edge (a, b) gives 3a/4 + b/4, a/4 + 3b/4."""
    cut = []
    for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1]):
        cut.append((0.75 * ax + 0.25 * bx, 0.75 * ay + 0.25 * by))
        cut.append((0.25 * ax + 0.75 * bx, 0.25 * ay + 0.75 * by))
    return cut


def largest_turn(ring):
    """The largest change of direction at a vertex of a closed ring, degrees."""
    turns = []
    for a, b, c in zip(ring[-1:] + ring[:-1], ring, ring[1:] + ring[:1]):
        u, v = (b[0] - a[0], b[1] - a[1]), (c[0] - b[0], c[1] - b[1])
        turns.append(abs(math.degrees(math.atan2(u[0] * v[1] - u[1] * v[0],
                                                 u[0] * v[0] + u[1] * v[1]))))
    return max(turns)


def transformation():
    wgs84, national = osr.SpatialReference(), osr.SpatialReference()
    wgs84.ImportFromEPSG(4326)
    national.ImportFromEPSG(EPSG)
    for srs in (wgs84, national):
        srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)  # x = lon / east, y = lat / north
    return osr.CoordinateTransformation(wgs84, national), national


def write_shoreline(path, ring, srs, name):
    if os.path.exists(path):
        os.remove(path)
    source = ogr.GetDriverByName("GeoJSON").CreateDataSource(path)
    layer = source.CreateLayer("lake_balaton", srs, ogr.wkbPolygon, ["COORDINATE_PRECISION=1"])
    layer.CreateField(ogr.FieldDefn("name", ogr.OFTString))
    outer = ogr.Geometry(ogr.wkbLinearRing)
    for x, y in ring + ring[:1]:
        outer.AddPoint_2D(x, y)
    polygon = ogr.Geometry(ogr.wkbPolygon)
    polygon.AddGeometry(outer)
    feature = ogr.Feature(layer.GetLayerDefn())
    feature.SetField("name", name)
    feature.SetGeometry(polygon)
    layer.CreateFeature(feature)
    source = None
    return polygon


def shore_distance(ring, x, y):
    """Distance of the points (x, y) (arrays) to the closed polyline `ring`."""
    best = np.full(x.shape, np.inf)
    for (ax, ay), (bx, by) in zip(ring, ring[1:] + ring[:1]):
        ex, ey = bx - ax, by - ay
        t = np.clip(((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey), 0.0, 1.0)
        np.minimum(best, np.hypot(x - ax - t * ex, y - ay - t * ey), out=best)
    return best


def water_mask(polygon, srs, geotransform, columns, rows):
    """1 where a cell's centre lies inside the polygon (GDAL's rasterisation rule)."""
    memory = ogr.GetDriverByName("Memory").CreateDataSource("")
    layer = memory.CreateLayer("shore", srs, ogr.wkbPolygon)
    feature = ogr.Feature(layer.GetLayerDefn())
    feature.SetGeometry(polygon)
    layer.CreateFeature(feature)
    mask = gdal.GetDriverByName("MEM").Create("", columns, rows, 1, gdal.GDT_Byte)
    mask.SetGeoTransform(geotransform)
    gdal.RasterizeLayer(mask, [1], layer, burn_values=[1])
    return mask.GetRasterBand(1).ReadAsArray().astype(bool)


def depth_profile(distance, deep):
    return D_SHORE + (deep - D_SHORE) * (1.0 - np.exp(-distance / SHELF))


def write_bed(path, ring, polygon, srs):
    west, east, south, north = polygon.GetEnvelope()
    margin = 3 * CELL
    x0, y1 = math.floor((west - margin) / CELL) * CELL, math.ceil((north + margin) / CELL) * CELL
    columns = int(math.ceil((east + margin - x0) / CELL))
    rows = int(math.ceil((y1 - (south - margin)) / CELL))
    geotransform = (x0, CELL, 0.0, y1, 0.0, -CELL)
    x = x0 + (np.arange(columns) + 0.5) * CELL
    y = y1 - (np.arange(rows) + 0.5) * CELL
    gx, gy = np.meshgrid(x, y)
    wet = water_mask(polygon, srs, geotransform, columns, rows)
    distance = shore_distance(ring, gx, gy)
    # The mean of d over the water is linear in D_DEEP: solve for the mean depth asked.
    shape_mean = np.mean(1.0 - np.exp(-distance[wet] / SHELF))
    deep = D_SHORE + (MEAN_DEPTH - D_SHORE) / shape_mean
    z = np.where(wet, -depth_profile(distance, deep),
                 np.where(distance < 1.5 * CELL, -D_SHORE, NO_DATA)).astype(np.float32)
    raster = gdal.GetDriverByName("GTiff").Create(path, columns, rows, 1, gdal.GDT_Float32,
                                                  ["COMPRESS=DEFLATE", "PREDICTOR=3"])
    raster.SetGeoTransform(geotransform)
    raster.SetProjection(srs.ExportToWkt())
    band = raster.GetRasterBand(1)
    band.SetNoDataValue(NO_DATA)
    band.WriteArray(z)
    raster = None
    depths = -z[wet].astype(float)
    return columns, rows, deep, depths.mean(), depths.max()


def main():
    folder = os.path.normpath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "xml_cases", "data"))
    os.makedirs(folder, exist_ok=True)
    to_national, srs = transformation()
    gshhg = [tuple(to_national.TransformPoint(lon, lat)[:2]) for lon, lat in gmt_ring()]
    raw = write_shoreline(os.path.join(folder, "lake_balaton_gshhg.geojson"), gshhg, srs,
                          "Balaton (GSHHG 2.3.7, full resolution)")
    ring = gshhg
    for _ in range(CHAIKIN_PASSES):
        ring = chaikin(ring)
    polygon = write_shoreline(os.path.join(folder, "lake_balaton_shore.geojson"), ring, srs,
                              "Balaton (GSHHG 2.3.7, corners rounded by %d Chaikin passes)" %
                              CHAIKIN_PASSES)
    columns, rows, deep, mean, deepest = write_bed(os.path.join(folder, "lake_balaton_bed.tif"),
                                                   ring, polygon, srs)
    print("wrote %s:" % folder)
    for name, shape, vertices in (("lake_balaton_gshhg.geojson", raw, gshhg),
                                  ("lake_balaton_shore.geojson", polygon, ring)):
        print("  %s: %d vertices, largest turn %.1f degrees, %.2f km^2, shore %.1f km" %
              (name, len(vertices), largest_turn(vertices), shape.GetArea() / 1e6,
               shape.Boundary().Length() / 1e3))
    print("  lake_balaton_bed.tif: %d x %d cells of %g m; D_DEEP %.3f m, mean depth %.3f m, "
          "deepest cell %.3f m" % (columns, rows, CELL, deep, mean, deepest))


if __name__ == "__main__":
    main()
