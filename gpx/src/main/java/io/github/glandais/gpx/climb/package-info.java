/**
 * Climb detection on an elevation profile: {@link io.github.glandais.gpx.climb.ClimbDetector}
 * returns {@link io.github.glandais.gpx.climb.Climb}s with their parts, Strava category and FIETS
 * index.
 *
 * <pre>{@code
 * new GPXPerDistance().computeOnePointPerDistance(path, 10.0);
 * new SmoothService().smoothEle(path, 150.0);
 * for (Climb c : new ClimbDetector().getClimbs(path)) {
 *     System.out.printf(Locale.ROOT, "%.1f km at %.1f %%%n", c.lengthM() / 1000, c.gradePct());
 * }
 * }</pre>
 */
package io.github.glandais.gpx.climb;
