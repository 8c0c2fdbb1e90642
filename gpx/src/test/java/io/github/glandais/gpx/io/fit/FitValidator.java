package io.github.glandais.gpx.io.fit;

import static org.junit.jupiter.api.Assertions.assertTrue;

import com.garmin.fit.Decode;
import com.garmin.fit.File;
import com.garmin.fit.FileIdMesg;
import com.garmin.fit.Mesg;
import com.garmin.fit.MesgNum;
import com.garmin.fit.plugins.ActivityFileValidationPlugin;
import com.garmin.fit.plugins.ActivityFileValidationResult;
import java.io.ByteArrayInputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * The Garmin SDK's own file validator, in process: the {@link ActivityFileValidationPlugin} that
 * {@code java -cp fit.jar com.garmin.fit.csv.CSVTool -t -b FILE.fit out.csv} runs (it prints one
 * PASSED/FAILED/WARNING/SKIPPED line per check).
 */
public final class FitValidator {

    private FitValidator() {}

    /** @return every check's result */
    static List<ActivityFileValidationResult> validate(byte[] fit) {
        ActivityFileValidationPlugin plugin = new ActivityFileValidationPlugin();
        List<Mesg> all = new ArrayList<>();
        new Decode().read(new ByteArrayInputStream(fit), m -> {
            plugin.onIncomingMesg(m);
            all.add(m);
        });
        plugin.onBroadcast(all);
        return plugin.getResults();
    }

    /**
     * The three checks of the activity validator that a course fails by definition (its file type is
     * course, and a course has no activity or session message); every other check applies.
     */
    public static final Set<String> ACTIVITY_ONLY_CHECKS =
            Set.of("FileId Message Type Is Activity", "Activity Message Exists", "Session Message Exists");

    /** @return the failed checks, one line each (for a course, the activity-only checks excluded) */
    public static List<String> failures(byte[] fit) {
        boolean course = false;
        for (Mesg m : FitTestSupport.decodeChecked(fit)) {
            if (m.getNum() == MesgNum.FILE_ID) {
                course = new FileIdMesg(m).getType() == File.COURSE;
                break;
            }
        }
        List<String> out = new ArrayList<>();
        for (ActivityFileValidationResult r : validate(fit)) {
            if (course && ACTIVITY_ONLY_CHECKS.contains(r.getName())) {
                continue;
            }
            if (r.getStatus() == ActivityFileValidationResult.Status.FAILED) {
                out.add(r.getName() + ": " + r.getDescription());
            }
        }
        return out;
    }

    /** Asserts that the SDK validator finds no failure (and that it ran checks at all). */
    public static void assertValid(byte[] fit, String what) {
        List<ActivityFileValidationResult> results = validate(fit);
        assertTrue(results.size() >= 20, what + ": the validator ran only " + results.size() + " checks");
        List<String> failed = failures(fit);
        assertTrue(failed.isEmpty(), what + ": SDK validator failures: " + failed);
    }

    /**
     * For a FIT → FIT edit, which keeps the device's messages: asserts that the validator finds no
     * failure in {@code written} that it does not find in {@code source} (a device file that fails a
     * check, e.g. without {@code local_timestamp}, still fails it after an edit that does not touch
     * that message).
     */
    public static void assertNoNewFailures(byte[] source, byte[] written, String what) {
        List<ActivityFileValidationResult> results = validate(written);
        assertTrue(results.size() >= 20, what + ": the validator ran only " + results.size() + " checks");
        Set<String> before = new java.util.HashSet<>(failures(source));
        List<String> added = new ArrayList<>();
        for (String f : failures(written)) {
            if (!before.contains(f)) {
                added.add(f);
            }
        }
        assertTrue(added.isEmpty(), what + ": SDK validator failures the source did not have: " + added);
    }
}
