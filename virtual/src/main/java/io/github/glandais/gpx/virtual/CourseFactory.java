package io.github.glandais.gpx.virtual;

import io.github.glandais.gpx.data.GPXPath;
import java.time.Instant;

/**
 * Makes the {@link Course} of one path of a document (same rider, bike and providers for every
 * path). {@code Course::getDefault} is the specification's default course.
 */
@FunctionalInterface
public interface CourseFactory {

    /**
     * @param path the path to ride
     * @param start its start time
     * @return the course
     */
    Course create(GPXPath path, Instant start);
}
