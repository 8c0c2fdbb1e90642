package io.github.glandais.gpx.climb;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Labels a reader understands on their own: never a bare "2". */
class ClimbCategoryTest {

    @Test
    void labelsAreStravasWords() {
        assertEquals(
                List.of("NC", "Cat 4", "Cat 3", "Cat 2", "Cat 1", "HC"),
                Arrays.stream(ClimbCategory.values()).map(ClimbCategory::label).toList());
    }
}
