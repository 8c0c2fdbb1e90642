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

  <artifactId>virtual</artifactId>
  <name>gpx2web virtual</name>

  <properties>
    <module.name>io.github.glandais.gpx2web.virtual</module.name>
  </properties>

  <dependencies>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>gpx</artifactId></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>gpx</artifactId><type>test-jar</type><scope>test</scope></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>hr</artifactId></dependency>
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-databind</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-nop</artifactId><scope>test</scope></dependency>
    <dependency><groupId>com.code-intelligence</groupId><artifactId>jazzer-junit</artifactId><scope>test</scope></dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <!-- Jazzer's agent logs on System.err once attached: its tests run in their own JVM (gpx/pom.xml) -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <executions>
          <execution>
            <id>default-test</id>
            <configuration>
              <excludes combine.children="append">
                <exclude>**/JazzerEnhancerFuzzTest.java</exclude>
              </excludes>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <profile>
      <!-- regression mode of the Jazzer tests in the normal build; not when -Dtest picks the tests -->
      <id>jazzer</id>
      <activation><property><name>!test</name></property></activation>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-surefire-plugin</artifactId>
            <executions>
              <execution>
                <id>jazzer-regression</id>
                <goals><goal>test</goal></goals>
                <configuration>
                  <includes><include>**/JazzerEnhancerFuzzTest.java</include></includes>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>

</project>
