package io.github.glandais.gpx.cli;

import java.lang.annotation.ElementType;
import java.lang.annotation.Retention;
import java.lang.annotation.RetentionPolicy;
import java.lang.annotation.Target;

/**
 * The physical range of a numeric option, checked centrally ({@link OptionRanges}) before any
 * command runs: a value outside it is one line naming the option and the range, exit code 2. Every
 * numeric option of the command line carries one ({@code OptionRangesTest} checks it), and the
 * README's table lists them.
 */
@Retention(RetentionPolicy.RUNTIME)
@Target(ElementType.FIELD)
@interface OptionRange {
    /** @return the smallest value */
    double min();

    /** @return the largest value */
    double max();

    /** @return whether {@link #min()} itself is refused */
    boolean minExclusive() default false;

    /** @return the unit, as the help writes it ({@code "kg"}, {@code "m/s"}), empty for none */
    String unit() default "";
}
