package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPX;
import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PathType;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.List;

/**
 * The files of a virtual ride, one per ridden path (as {@code virtualize} writes them, on the command
 * line and in a Spark job): the ride as a track, in a document carrying the source's metadata.
 */
public final class RideDocuments {

    private RideDocuments() {}

    /**
     * The suffix of a ride's output names ({@code <name><suffix>.gpx}): the rides are the document's
     * non-empty paths (empty ones are skipped and not counted), numbered from 1 in order; a document
     * with a single ride has no suffix.
     *
     * @param gpx the document
     * @param pathIndex the index of a non-empty path in {@link GPX#getPaths()}
     * @return {@code ""} when the document has one non-empty path, else {@code "_"} and the ride's
     *     number
     * @throws IllegalArgumentException when the path at {@code pathIndex} is empty
     */
    public static String outputSuffix(GPX gpx, int pathIndex) {
        List<GPXPath> paths = gpx.getPaths();
        if (paths.get(pathIndex).isEmpty()) {
            throw new IllegalArgumentException("path " + (pathIndex + 1) + " is empty: it is not ridden");
        }
        int rides = 0;
        int number = 0;
        for (int k = 0; k < paths.size(); k++) {
            if (!paths.get(k).isEmpty()) {
                rides++;
                if (k == pathIndex) {
                    number = rides;
                }
            }
        }
        return rides == 1 ? "" : "_" + number;
    }

    /**
     * A ride is a track: a route is copied into a track (same points, segments, values and derived
     * flags); a track is returned as it is.
     *
     * @param path a ridden path
     * @return the path itself when it is a track, else a new track
     */
    public static GPXPath asTrack(GPXPath path) {
        if (path.getType() == PathType.TRACK) {
            return path;
        }
        GPXPath track = new GPXPath(path.getName(), PathType.TRACK);
        track.setActivityType(path.getActivityType());
        for (int i = 0; i < path.size(); i++) {
            track.addPoint(path.get(PropertyKeys.lat, i), path.get(PropertyKeys.lon, i));
            track.setSegment(i, path.getSegment(i));
        }
        for (PropertyKeys key : PropertyKeys.values()) {
            if (key != PropertyKeys.lat && key != PropertyKeys.lon && path.has(key)) {
                track.setValues(key, path.values(key));
                track.setDerived(key, path.isDerived(key));
            }
        }
        track.computeArrays();
        return track;
    }

    /**
     * The document of one ride: the source's metadata and creator (after {@link
     * GPXEnhancer#virtualize(GPX, java.time.Instant, CourseFactory, boolean)}, this library), its name
     * (the ride's when the source has none), the ride's start as the metadata time, the source's
     * waypoints, and the ride.
     *
     * @param source the virtualized document
     * @param ride one of its rides, as a track
     * @return a new document holding only that ride
     */
    public static GPX document(GPX source, GPXPath ride) {
        GPX doc = new GPX(null, List.of(ride), source.getWaypoints());
        doc.copyMetadataFrom(source);
        doc.setName(source.getName() == null ? ride.getName() : source.getName());
        doc.setTime(ride.getStartTime().orElse(null));
        return doc;
    }
}
