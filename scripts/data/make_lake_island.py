#!/usr/bin/python3
"""Makes the synthetic lake with one island of xml_cases/lake_island.xml:

    scripts/data/make_lake_island.py [OUT_FOLDER]      (default: xml_cases/data)

writes OUT_FOLDER/lake_island_shore.geojson (one polygon: the shore as the outer ring, the island
as its interior ring) and OUT_FOLDER/lake_island_bed.tif (the bed elevation z in metres, negative
under water, no-data outside the lake and on the island), both in EPSG:32633 (UTM zone 33N), the
lake centred near Trebon, Czech Republic (49.0 N, 14.8 E). Nothing here is surveyed: the shapes
and depths are formulas, chosen smooth at the SPH kernel scale (docs/real-lakes.md).

Geometry, in the lake's own frame (xi along the long axis, rotated `ROTATION` counter-clockwise
from east, origin at CENTRE):
- shore: the ellipse (xi / A)^2 + (eta / C)^2 = 1, A = 1250 m, C = 900 m, as a 160-vertex ring;
- island: the circle of radius 480 m about (250, 100) m, as a 64-vertex ring; at the default
  dx = 25 m (support radius R0 = 2 hdx dx = 80 m) that is 6 R0, and its shore is 300 m (3.8 R0)
  from the lake's at the narrowest;
- depth d = 1.2 + 2.8 (1 - rho^2) (1 - exp(-s / 150 m)) (1 + 0.25 xi / A), rho^2 the ellipse's
  (xi / A)^2 + (eta / C)^2 and s the distance from the island's shore: 1.2 m on both shores,
  about 3.5 m in the deepest part, deeper towards the east end; z = -d.
The raster (20 m cells) holds a value in every cell whose centre lies in the water or within one
cell of it (the formula carried on), so that the nearest cell centre to any point in the water
is valid; every other cell is no-data (-9999).

Needs GDAL's Python bindings (Debian python3-gdal), installed with apt-get when missing."""
import math
import os
import struct
import subprocess
import sys

try:
    from osgeo import gdal, ogr, osr
except ImportError:
    subprocess.check_call(["apt-get", "install", "-y", "python3-gdal"])
    from osgeo import gdal, ogr, osr

EPSG = 32633
CENTRE = (484000.0, 5429700.0)  # UTM 33N easting, northing of (49.02 N, 14.78 E), rounded
ROTATION = math.radians(20.0)
A, C = 1250.0, 900.0
ISLAND_CENTRE, ISLAND_RADIUS = (250.0, 100.0), 480.0
SHORE_VERTICES, ISLAND_VERTICES = 160, 64
CELL, NO_DATA = 20.0, -9999.0


def to_world(xi, eta):
    c, s = math.cos(ROTATION), math.sin(ROTATION)
    return CENTRE[0] + c * xi - s * eta, CENTRE[1] + s * xi + c * eta


def to_lake(x, y):
    c, s = math.cos(ROTATION), math.sin(ROTATION)
    dx, dy = x - CENTRE[0], y - CENTRE[1]
    return c * dx + s * dy, -s * dx + c * dy


def shore_ring():
    return [to_world(A * math.cos(t), C * math.sin(t))
            for t in (2 * math.pi * k / SHORE_VERTICES for k in range(SHORE_VERTICES))]


def island_ring():
    # Clockwise, as an interior ring is by the GeoJSON standard (RFC 7946, 3.1.6).
    return [to_world(ISLAND_CENTRE[0] + ISLAND_RADIUS * math.cos(t),
                     ISLAND_CENTRE[1] + ISLAND_RADIUS * math.sin(t))
            for t in (-2 * math.pi * k / ISLAND_VERTICES for k in range(ISLAND_VERTICES))]


def island_distance(xi, eta):
    return math.hypot(xi - ISLAND_CENTRE[0], eta - ISLAND_CENTRE[1]) - ISLAND_RADIUS


def depth(xi, eta):
    rho2 = (xi / A) ** 2 + (eta / C) ** 2
    s = max(island_distance(xi, eta), -CELL)
    return 1.2 + 2.8 * (1 - rho2) * (1 - math.exp(-s / 150.0)) * (1 + 0.25 * xi / A)


def shore_distance(xi, eta):
    """Distance into the water (negative outside) to first order: (1 - f) / |grad f| with
    f = sqrt(rho^2), exact on the ellipse; the island's distance where that is nearer."""
    f = math.hypot(xi / A, eta / C)
    gradient = math.hypot(xi / (A * A), eta / (C * C)) / max(f, 1e-12)
    return min((1 - f) / max(gradient, 1e-12), island_distance(xi, eta))


def write_shoreline(path, srs):
    if os.path.exists(path):
        os.remove(path)
    source = ogr.GetDriverByName("GeoJSON").CreateDataSource(path)
    layer = source.CreateLayer("lake_island", srs, ogr.wkbPolygon, ["COORDINATE_PRECISION=3"])
    layer.CreateField(ogr.FieldDefn("name", ogr.OFTString))
    polygon = ogr.Geometry(ogr.wkbPolygon)
    for points in (shore_ring(), island_ring()):
        ring = ogr.Geometry(ogr.wkbLinearRing)
        for x, y in points + points[:1]:
            ring.AddPoint_2D(x, y)
        polygon.AddGeometry(ring)
    feature = ogr.Feature(layer.GetLayerDefn())
    feature.SetField("name", "lake_island (synthetic)")
    feature.SetGeometry(polygon)
    layer.CreateFeature(feature)
    source = None


def write_bed(path, srs):
    corners = [to_world(A * math.cos(t), C * math.sin(t))
               for t in (2 * math.pi * k / 720 for k in range(720))]
    margin = 3 * CELL
    x0 = math.floor((min(p[0] for p in corners) - margin) / CELL) * CELL
    x1 = math.ceil((max(p[0] for p in corners) + margin) / CELL) * CELL
    y0 = math.floor((min(p[1] for p in corners) - margin) / CELL) * CELL
    y1 = math.ceil((max(p[1] for p in corners) + margin) / CELL) * CELL
    columns, rows = int(round((x1 - x0) / CELL)), int(round((y1 - y0) / CELL))
    values = []
    for row in range(rows):
        y = y1 - (row + 0.5) * CELL
        for column in range(columns):
            xi, eta = to_lake(x0 + (column + 0.5) * CELL, y)
            values.append(-depth(xi, eta) if shore_distance(xi, eta) > -CELL else NO_DATA)
    raster = gdal.GetDriverByName("GTiff").Create(path, columns, rows, 1, gdal.GDT_Float32,
                                                  ["COMPRESS=DEFLATE", "PREDICTOR=3"])
    raster.SetGeoTransform((x0, CELL, 0.0, y1, 0.0, -CELL))
    raster.SetProjection(srs.ExportToWkt())
    band = raster.GetRasterBand(1)
    band.SetNoDataValue(NO_DATA)
    band.WriteRaster(0, 0, columns, rows, struct.pack("%df" % len(values), *values))
    raster = None
    return columns, rows, x0, y1


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "xml_cases", "data")
    os.makedirs(folder, exist_ok=True)
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(EPSG)
    write_shoreline(os.path.join(folder, "lake_island_shore.geojson"), srs)
    columns, rows, x0, y1 = write_bed(os.path.join(folder, "lake_island_bed.tif"), srs)
    print("wrote %s: lake_island_shore.geojson (%d + %d vertices), lake_island_bed.tif "
          "(%d x %d cells of %g m from (%g, %g))" % (folder, SHORE_VERTICES, ISLAND_VERTICES,
                                                     columns, rows, CELL, x0, y1))


if __name__ == "__main__":
    main()
