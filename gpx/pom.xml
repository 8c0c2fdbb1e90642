<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>io.github.glandais.gpx2web</groupId>
    <artifactId>gpx2web-parent</artifactId>
    <version>1.0.0-SNAPSHOT</version>
  </parent>

  <artifactId>gpx</artifactId>
  <name>gpx2web gpx</name>

  <properties>
    <module.name>io.github.glandais.gpx2web.gpx</module.name>
  </properties>

  <dependencies>
    <dependency><groupId>com.garmin</groupId><artifactId>fit</artifactId></dependency>
    <dependency><groupId>com.twelvemonkeys.imageio</groupId><artifactId>imageio-webp</artifactId></dependency>
    <dependency><groupId>com.github.ben-manes.caffeine</groupId><artifactId>caffeine</artifactId></dependency>
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-databind</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>com.fasterxml</groupId><artifactId>aalto-xml</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-nop</artifactId><scope>test</scope></dependency>
    <dependency><groupId>com.code-intelligence</groupId><artifactId>jazzer-junit</artifactId><scope>test</scope></dependency>
    <!-- CorpusSkipReport (a TestExecutionListener of the test-jar): one console line per corpus test class skipped -->
    <dependency><groupId>org.junit.platform</groupId><artifactId>junit-platform-launcher</artifactId><scope>test</scope></dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <!-- the tests are compiled into this module (it has a module-info): the local tile server and the CPU-time tests read jdk.httpserver and java.management, which the library does not need -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <executions>
          <execution>
            <id>default-testCompile</id>
            <configuration>
              <compilerArgs combine.children="append">
                <arg>--add-modules</arg>
                <arg>jdk.httpserver,java.management</arg>
                <arg>--add-reads</arg>
                <arg>io.github.glandais.gpx2web.gpx=jdk.httpserver,java.management</arg>
              </compilerArgs>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- Jazzer's agent, once attached by a @FuzzTest, logs on System.err every class it instruments:
             its tests run in their own JVM, apart from the tests that check that nothing is printed
             (docs/fuzzing.md) -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <executions>
          <execution>
            <id>default-test</id>
            <configuration>
              <excludes combine.children="append">
                <exclude>**/JazzerFuzzTest.java</exclude>
                <exclude>**/FastPathJazzerFuzzTest.java</exclude>
              </excludes>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- test utilities (corpus locator, local tile server) shared with the other modules -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
            <configuration>
              <!-- not the gpx module's name: the other modules' tests compile on the module path
                   (their main code has a module-info) and must see this jar as a separate one -->
              <archive>
                <manifestEntries>
                  <Automatic-Module-Name>io.github.glandais.gpx2web.gpx.tests</Automatic-Module-Name>
                </manifestEntries>
              </archive>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <profile>
      <!-- the Jazzer tests of the normal build, each in its own JVM; not when -Dtest picks the tests
           (a targeted run, or the fuzzing command of docs/fuzzing.md) -->
      <id>jazzer</id>
      <activation><property><name>!test</name></property></activation>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-surefire-plugin</artifactId>
            <executions>
              <execution>
                <!-- regression mode: the stored inputs of JazzerFuzzTestInputs/ -->
                <id>jazzer-regression</id>
                <goals><goal>test</goal></goals>
                <configuration>
                  <includes>
                    <include>**/JazzerFuzzTest.java</include>
                    <include>**/FastPathJazzerFuzzTest.java</include>
                  </includes>
                </configuration>
              </execution>
              <execution>
                <!-- a bounded real fuzzing run of one target (Jazzer fuzzes one @FuzzTest per JVM):
                     the GPX readers then the analyses, 20 s -->
                <id>jazzer-fuzz</id>
                <goals><goal>test</goal></goals>
                <configuration>
                  <test>JazzerFuzzTest#gpxReadersThenAnalytics</test>
                  <environmentVariables><JAZZER_FUZZ>1</JAZZER_FUZZ></environmentVariables>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
