package io.github.glandais.gpx.data;

import java.util.ArrayList;
import java.util.List;

/**
 * A GPX document: its name (metadata {@code <name>}), creator, paths (tracks and routes, in file
 * order) and waypoints. The lists are mutable and owned by this object.
 */
public final class GPX {

    private String name;
    private String creator;
    private final List<GPXPath> paths;
    private final List<GPXWaypoint> waypoints;

    /** An empty document. */
    public GPX() {
        this(null, new ArrayList<>(), new ArrayList<>());
    }

    /**
     * @param name the document name, may be {@code null}
     * @param paths the paths (the list is copied)
     * @param waypoints the waypoints (the list is copied)
     */
    public GPX(String name, List<GPXPath> paths, List<GPXWaypoint> waypoints) {
        this.name = name;
        this.paths = new ArrayList<>(paths);
        this.waypoints = new ArrayList<>(waypoints);
    }

    /** @return the document name, or {@code null} */
    public String getName() {
        return name;
    }

    /** @param name the document name, may be {@code null} */
    public void setName(String name) {
        this.name = name;
    }

    /** @return the creator attribute as read, or {@code null} */
    public String getCreator() {
        return creator;
    }

    /** @param creator the creator, may be {@code null} */
    public void setCreator(String creator) {
        this.creator = creator;
    }

    /** @return the paths, mutable */
    public List<GPXPath> getPaths() {
        return paths;
    }

    /** @return the waypoints, mutable */
    public List<GPXWaypoint> getWaypoints() {
        return waypoints;
    }

    /** @return the total number of points over all paths */
    public long getPointCount() {
        long n = 0;
        for (GPXPath p : paths) {
            n += p.size();
        }
        return n;
    }

    @Override
    public String toString() {
        return "GPX{name=" + name + ", paths=" + paths.size() + ", waypoints=" + waypoints.size() + '}';
    }
}
