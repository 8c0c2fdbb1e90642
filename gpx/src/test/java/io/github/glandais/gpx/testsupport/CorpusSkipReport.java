package io.github.glandais.gpx.testsupport;

import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.platform.engine.TestExecutionResult;
import org.junit.platform.engine.TestSource;
import org.junit.platform.engine.support.descriptor.ClassSource;
import org.junit.platform.engine.support.descriptor.MethodSource;
import org.junit.platform.launcher.TestExecutionListener;
import org.junit.platform.launcher.TestIdentifier;
import org.junit.platform.launcher.TestPlan;

/**
 * One console line per test class whose tests {@link TestData} skipped because the real-file corpus
 * is absent, e.g. {@code [corpus] FitFileReaderTest: 27 tests skipped: corpus ../shared/testdata not
 * found …}: the reason is otherwise only in surefire's XML. Registered through {@code
 * META-INF/services} in the gpx test-jar, so every module whose tests use {@code TestData} prints
 * it; written on {@code System.err} at the end of the class (surefire shows a forked JVM's stderr).
 */
public final class CorpusSkipReport implements TestExecutionListener {

    /** The start of every message {@link TestData} skips with. */
    static final String CORPUS_MARK = "corpus ";

    private final Map<String, AtomicInteger> skipped = new ConcurrentHashMap<>();
    private final Map<String, String> reason = new ConcurrentHashMap<>();

    @Override
    public void executionFinished(TestIdentifier id, TestExecutionResult result) {
        Optional<String> className = className(id.getSource().orElse(null));
        if (className.isEmpty()) {
            return;
        }
        if (result.getStatus() == TestExecutionResult.Status.ABORTED) {
            String message = result.getThrowable().map(Throwable::getMessage).orElse("");
            int at = message == null ? -1 : message.indexOf(CORPUS_MARK);
            if (at >= 0) {
                skipped.computeIfAbsent(className.get(), k -> new AtomicInteger())
                        .incrementAndGet();
                reason.putIfAbsent(className.get(), message.substring(at));
            }
        }
        if (id.isContainer() && id.getSource().orElse(null) instanceof ClassSource) {
            report(className.get());
        }
    }

    @Override
    public void testPlanExecutionFinished(TestPlan plan) {
        for (String c : skipped.keySet()) {
            report(c);
        }
    }

    private void report(String className) {
        AtomicInteger n = skipped.remove(className);
        if (n == null) {
            return;
        }
        String simple = className.substring(className.lastIndexOf('.') + 1);
        System.err.println("[corpus] " + simple + ": " + n.get() + (n.get() == 1 ? " test" : " tests")
                + " skipped: " + reason.remove(className)
                + " (-Dgpx2web.testdata=DIR points to it; README, \"The real-file corpus\")");
    }

    private static Optional<String> className(TestSource source) {
        if (source instanceof MethodSource m) {
            return Optional.of(m.getClassName());
        }
        if (source instanceof ClassSource c) {
            return Optional.of(c.getClassName());
        }
        return Optional.empty();
    }
}
