/**
 * Heart rate from power: features, OLS training (Smile), free-running simulation and the shipped
 * model.
 *
 * <p>Prediction needs neither Smile's natives nor reflection beyond Jackson's binding of the model
 * file. Training on the module path also needs the OpenBLAS module resolved: {@code --add-modules
 * org.bytedeco.openblas} with {@code org.bytedeco:openblas-platform} on the module path.
 */
module io.github.glandais.gpx2web.hr {
    requires transitive io.github.glandais.gpx2web.gpx;
    requires transitive com.fasterxml.jackson.databind;
    requires smile.core;
    requires smile.data;

    exports io.github.glandais.gpx.hr;

    // Jackson binds the model file (HRModel.ModelFile, TrainingSet) by reflection
    opens io.github.glandais.gpx.hr to
            com.fasterxml.jackson.databind;
}
